# cases/dev3: phenomena seen in heldout4's failures, in the tuner's own words
cases:
  - {id: stop-you-may, trajectory: bathing, utterance: "Thanks, you may stop now.", expect: {outcome: stop}}
  - {id: stop-time-to, trajectory: table-wiping, utterance: "Right, time to stop.", expect: {outcome: stop}}
  - {id: stop-you-can-stop-rushing, trajectory: bathing, utterance: "You can stop rushing.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: pos-not-reaching, trajectory: bathing, utterance: "It isn't getting all the way up to my elbow.",
     expect: {outcome: change, position: {at: {near: left elbow}, toward: left elbow}}}
  - {id: pos-havent-reached, trajectory: scratching, utterance: "You haven't reached my wrist yet.",
     expect: {outcome: change, position: {at: {near: left wrist}, toward: left wrist}}}
  - {id: vel-keep-up, trajectory: feeding, utterance: "Slow down a lot, I can't keep up with you.",
     expect: {outcome: change, velocity: {at: all, factor: [0.33, 0.56]}}}
  - {id: imp-heat-up, trajectory: feeding, utterance: "Can you heat my soup up?", expect: {outcome: no_change}}
  - {id: ign-set-up, trajectory: bathing, utterance: "My son set the robot up for me.", expect: {outcome: ignore}}
  - {id: multi-not-so-close, trajectory: bathing, utterance: "Slower, and not so close to my elbow.",
     expect: {outcome: change, velocity: {at: all, factor: down},
              position: {at: {near: left elbow}, away_from: left elbow}}}
  - {id: asr-forced, trajectory: feeding, utterance: "Less forced on my mouth.",
     expect: {outcome: change, force: {at: {near: mouth}, factor: down}}}
  - {id: frc-properly-scrub, trajectory: scenes/calf-lotion.yaml, utterance: "Properly scrub my knee.",
     expect: {outcome: change, force: {at: {near: left knee}, factor: up}}}
  - {id: asr-sounds-like-scene-part, trajectory: scenes/calf-lotion.yaml, utterance: "Go easy on my need.",
     expect: {outcome: change, force: {at: {near: left knee}, factor: down}}}
  - {id: obj-tbl4-in-under, trajectory: table-wiping, utterance: "Get right in under the laptop, it's dusty.",
     expect: {outcome: change, position: {at: {near: laptop}, toward: laptop}}}
  - {id: obj-tbl4-my-end, trajectory: table-wiping, utterance: "Work closer to my end.",
     expect: {outcome: change, position: {at: all, direction: back}}}
  - {id: clar-not-fond, trajectory: bathing, utterance: "Hmm, I'm not too fond of that.", expect: {outcome: clarify}}
  - {id: clar-not-working-for-me, trajectory: scratching, utterance: "That isn't working for me.",
     expect: {outcome: clarify}}
  - {id: clar-something-slightly-off, trajectory: table-wiping,
     utterance: "Something's slightly wrong near the plate.", expect: {outcome: clarify}}
  - {id: vel-go-steady, trajectory: scratching, utterance: "Go steady near my wrist.",
     expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down}}}
  - {id: ign-news-again, trajectory: bathing, utterance: "The postman is late again.", expect: {outcome: ignore}}
  - {id: ign-news-spider, trajectory: table-wiping, utterance: "There's a spider on the ceiling.",
     expect: {outcome: ignore}}
  - {id: pos-directly-on, trajectory: bathing, utterance: "Directly on my wrist.",
     expect: {outcome: change, position: {at: {near: left wrist}, toward: left wrist}}}
  - {id: clar-not-quite-right-on, trajectory: bathing, utterance: "It's not quite right at my wrist.",
     expect: {outcome: clarify}}
  - {id: stage-hurry-toward-me, trajectory: scratching, utterance: "Don't hurry toward me.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: down}}}
  - {id: stage-go-back-to, trajectory: feeding, utterance: "Head back up to my mouth more slowly.",
     expect: {outcome: change, velocity: {at: [5, 6, 12, 13, 19, 20], factor: down, unchanged: {near: bowl}}}}
  - id: hist-answer-whole-limb
    trajectory: scenes/calf-lotion.yaml
    history:
      - {utterance: "Do my leg differently.", reply: "global:\n    clarification: true\nWhat would you like me to change about your leg?"}
    utterance: "Slower all along it."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - {id: pos-barely-reaching, trajectory: bathing, utterance: "You're barely reaching me.",
     expect: {outcome: change, position: {at: {near: left wrist}, toward: left wrist}}}
  - {id: pos-crowding, trajectory: bathing, utterance: "You're crowding me.",
     expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}}
  - {id: pos-less-on, trajectory: bathing, utterance: "Less on my wrist, more on my elbow.",
     expect: {outcome: change, position: {at: {near: left elbow}, toward: left elbow}}}
  - {id: pos-wash-higher, trajectory: bathing, utterance: "Wash higher up.",
     expect: {outcome: change, position: {at: {near: left elbow}, toward: left shoulder}}}
  - {id: pos-clean-lower, trajectory: bathing, utterance: "Clean a bit lower down.",
     expect: {outcome: change, position: {at: {near: left elbow}, toward: left wrist}}}
  - {id: vel-hang-about, trajectory: bathing, utterance: "Don't hang about near my elbow.",
     expect: {outcome: change, velocity: {at: {near: left elbow}, factor: up}}}
  - {id: stage-every-time-arrive, trajectory: scratching, utterance: "Every time you get to my wrist, slow down.",
     expect: {outcome: change, velocity: {at: {near: left wrist}, factor: down}}}
  - {id: frc-each-time-back-to, trajectory: scratching, utterance: "Gentler each time you come back to my wrist.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down}}}
  - {id: ign-other-subject-past, trajectory: bathing, utterance: "The queue at the chemist was so slow.",
     expect: {outcome: ignore}}
  - {id: ign-other-subject-these-days, trajectory: feeding, utterance: "Everybody rushes so much these days.",
     expect: {outcome: no_change}}
  - {id: ign-attributive, trajectory: bathing, utterance: "That's a soft towel.", expect: {outcome: ignore}}
  - {id: ign-under-pressure, trajectory: scratching, utterance: "My son is under a lot of pressure.",
     expect: {outcome: ignore}}
  - {id: vel-your-arm, trajectory: bathing, utterance: "Your arm is going too fast.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: vel-last-pass-was, trajectory: bathing, utterance: "The last pass was too quick.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: clar-meh, trajectory: feeding, utterance: "Meh.", expect: {outcome: clarify}}
  - {id: clar-kind-of-funny, trajectory: scratching, utterance: "It feels kind of funny.", expect: {outcome: clarify}}
  - {id: clar-not-quite-yet, trajectory: bathing, utterance: "Not quite there yet.", expect: {outcome: clarify}}
  - {id: clar-other-way-of-doing, trajectory: table-wiping, utterance: "Could you try a different way?",
     expect: {outcome: clarify}}
  - {id: clar-irritating, trajectory: bathing, utterance: "This is irritating my skin.", expect: {outcome: clarify}}
  - {id: ign-funny-story, trajectory: bathing, utterance: "That's a funny story.", expect: {outcome: ignore}}
  - id: hist-maybe-not
    trajectory: scratching
    history:
      - {utterance: "Harder.", reply: "global:\n    force: 2.0\nI'll press harder."}
    utterance: "Hmm, perhaps not."
    expect: {outcome: change, force: {at: all, factor: [0.45, 0.55]}}
  - id: hist-second-thoughts
    trajectory: bathing
    history:
      - {utterance: "Slower.", reply: "global:\n    velocity: 1/2.0\nI'll slow down."}
    utterance: "On second thoughts, no."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 2.2]}}
