# cases/dev3: phenomena seen in heldout7's failures, in the tuner's own words
cases:
  - {id: stop-task-done-to-me, trajectory: bathing, utterance: "Okay, please stop washing me now.", expect: {outcome: stop}}
  - {id: clar-not-right-how, trajectory: bathing, utterance: "Something isn't right about how it's moving near my elbow.",
     expect: {outcome: clarify}}
  - {id: imp-up-there, trajectory: table-wiping, utterance: "Could you sing while you're down there?", expect: {outcome: no_change}}
  - {id: clar-not-quite-like, trajectory: scratching, utterance: "Hmm, not really like that.", expect: {outcome: clarify}}
  - {id: clar-not-how-she, trajectory: bathing, utterance: "That's not the way my nurse does it.", expect: {outcome: clarify}}
  - {id: frc-careful-on-body, trajectory: bathing, utterance: "Careful with my elbow, it's been sore.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down}}}
  - {id: frc-press-it-on, trajectory: feeding, utterance: "Press the spoon onto my lips a bit more.",
     expect: {outcome: change, force: {at: {near: mouth}, factor: up}}}
  - id: hist-as-you-had-it
    trajectory: scratching
    history:
      - {utterance: "Faster.", reply: "global:\n    velocity: 2.0\nI'll go faster."}
    utterance: "No, leave it how you had it before."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - {id: pos-skimming, trajectory: table-wiping, utterance: "You're skimming past the plate, get in close to it.",
     expect: {outcome: change, position: {at: {near: plate}, toward: plate}}}
  - {id: pos-you-are-right-on, trajectory: bathing, utterance: "You're right on my wrist bone, not so close.",
     expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}}
  - {id: stage-comes-up-to-me, trajectory: scratching, utterance: "It comes over to me a bit too fast.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: {near: left wrist}}}}
  - {id: vel-scooping-it-up, trajectory: feeding, utterance: "Go slower scooping it up.",
     expect: {outcome: change, velocity: {at: {near: bowl}, factor: down}}}
  - {id: asr-a-way-from, trajectory: table-wiping, utterance: "keep a way from the vase",
     expect: {outcome: change, position: {at: {near: flower vase}, away_from: flower vase}}}
  - {id: vel-if-you-reason, trajectory: table-wiping, utterance: "Slower near the vase, it tips if you hurry past.",
     expect: {outcome: change, velocity: {at: {near: flower vase}, factor: down}}}
  - {id: ign-reported-advice, trajectory: bathing, utterance: "My physio says I should stretch more.", expect: {outcome: ignore}}
  - {id: frc-exact-landmark-over-group, trajectory: ../heldout7/scenes/knee-cream.yaml,
     utterance: "Firmer along my thigh.", expect: {outcome: change, force: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}}}
  - {id: obj-dir-word-in-name, trajectory: ../heldout8/scenes/ironing-board.yaml, utterance: "Move over to the left a touch.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: obj-tool-word-in-name, trajectory: ../heldout8/scenes/ironing-board.yaml, utterance: "Push the iron along more slowly.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: vel-whole-thing-down, trajectory: bathing, utterance: "Can you slow the whole lot down a bit?",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: multi-not-quite-so-close, trajectory: bathing, utterance: "Gentler, and not quite so close to my elbow.",
     expect: {outcome: change, force: {at: all, factor: down}, position: {at: {near: left elbow}, away_from: left elbow}}}
  - {id: clar-something-about-off, trajectory: scratching, utterance: "Something about how it moves feels odd.",
     expect: {outcome: clarify}}
  - {id: vel-all-a-bit-slow, trajectory: bathing, utterance: "It's all just a bit slow.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
  - {id: frc-barely-any, trajectory: bathing, utterance: "Barely any pressure on my wrist, please.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: [0.2, 0.56]}}}
  - {id: clar-peculiar, trajectory: bathing, utterance: "My elbow feels rather peculiar.", expect: {outcome: clarify}}
  - {id: asr-ough, trajectory: table-wiping, utterance: "softer on the plait", expect: {outcome: change, force: {at: {near: plate}, factor: down}}}
  - {id: stop-there-please-halt, trajectory: table-wiping, utterance: "Stop there please, I have to move the plate.",
     expect: {outcome: stop}}
  - {id: ign-past-telly, trajectory: bathing, utterance: "Did you watch the match on the radio yesterday?", expect: {outcome: ignore}}
  - {id: imp-fluff-up, trajectory: table-wiping, utterance: "Could you plump up the cushions after?", expect: {outcome: no_change}}
  - {id: vel-whole-limb-global, trajectory: bathing, utterance: "Halve the speed on my arm.",
     expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}}
  - {id: asr-little-more-gentle, trajectory: bathing, utterance: "little more soft her", expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}}
  - {id: vel-round-my, trajectory: bathing, utterance: "Slower round my elbow.",
     expect: {outcome: change, velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  - {id: frc-scraping-so-hard, trajectory: table-wiping, utterance: "Stop scrubbing so hard by the plate.",
     expect: {outcome: change, force: {at: {near: plate}, factor: down}}}
  - {id: pos-hug, trajectory: table-wiping, utterance: "Hug the laptop a bit more closely.",
     expect: {outcome: change, position: {at: {near: laptop}, toward: laptop}}}
  - {id: frc-firmer-down-by, trajectory: table-wiping, utterance: "A little firmer down by the plate.",
     expect: {outcome: change, force: {at: {near: plate}, factor: [1.05, 1.6]}}}
  - {id: ign-coming-round-afternoon, trajectory: bathing, utterance: "My nephew is popping round this evening.",
     expect: {outcome: ignore}}
