# cases/dev3: phenomena seen in the failures of the demoted heldout3-heldout10, in the tuner's own words
cases:
  # feeding: "back to the bowl" is the trip back from the mouth, the last one included
  - {id: stage-feed-return-trip, trajectory: feeding, utterance: "Could you hurry on the return to the bowl?",
     expect: {outcome: change, velocity: {at: [8, 15, 22], factor: up, unchanged: [7, 14, 21, 6, 13, 20]}}}
  - {id: stage-feed-journey-back, trajectory: feeding, utterance: "On your journey back to the bowl, go slower.",
     expect: {outcome: change, velocity: {at: [8, 15, 22], factor: down, unchanged: [3, 4, 7, 14, 21]}}}
  - {id: stage-feed-carry-back, trajectory: feeding, utterance: "Carry the spoon back to the bowl a bit quicker.",
     expect: {outcome: change, velocity: {at: [8, 15, 22], factor: [1.05, 1.6], unchanged: [7, 14, 21]}}}
  # the lead-in before anything is reached; "the very" says which part, not how much
  - {id: stage-feed-very-beginning, trajectory: feeding, utterance: "Slower at the very beginning.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: [0.45, 0.55], unchanged: [3, 4, 7]}}}
  - {id: stage-feed-first-time, trajectory: feeding, utterance: "The first time you come over, take it slower.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [7, 14]}}}
  - {id: stage-feed-very-end, trajectory: feeding, utterance: "At the very end, go quicker.",
     expect: {outcome: change, velocity: {at: [23], factor: [1.9, 2.1], unchanged: [7, 14, 21]}}}
  - {id: stage-bath-right-at-end, trajectory: bathing, utterance: "Right at the end, take it slower.",
     expect: {outcome: change, velocity: {at: [19], factor: down, unchanged: [3, 4, 15, 16]}}}
  - {id: stage-feed-put-away, trajectory: feeding, utterance: "While you're putting the spoon away, move quicker.",
     expect: {outcome: change, velocity: {at: [22], factor: up, unchanged: [7, 14, 21]}}}
  # jabbing / prodding / pushing a tool into a place: too much force there
  - {id: frc-feed-prodding, trajectory: feeding, utterance: "Quit prodding the spoon at my lips.",
     expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}}
  - {id: frc-bath-poking-cloth, trajectory: bathing, utterance: "You're poking the cloth into my elbow, softer.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  - {id: frc-feed-push-less, trajectory: feeding, utterance: "Push the spoon on my lip a little less.",
     expect: {outcome: change, force: {at: {near: mouth}, factor: [0.6, 0.95], unchanged: {near: bowl}}}}
  - {id: multi-feed-ram-and-slow, trajectory: feeding, utterance: "Go slower and stop ramming the spoon into my lip.",
     expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}}
  - {id: frc-bath-scrubbing-away, trajectory: bathing, utterance: "You're scrubbing away too hard at my elbow.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  # "ever so" asks, it does not complain; an adverb before a speed word complains
  - {id: frc-bath-ever-so-careful, trajectory: bathing, utterance: "Be ever so soft with my wrist.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}}
  - {id: vel-bath-ridiculously-slow, trajectory: bathing, utterance: "This is ridiculously slow.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
  - {id: vel-scr-unbearably, trajectory: scratching, utterance: "The pace is unbearably slow today.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
  # reasons said after the change ("it's sore where I fell on it", "the skin's dry there")
  - {id: frc-bath-sore-where, trajectory: bathing, utterance: "Softer at my wrist, it's sore where I fell on it.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}}
  - {id: frc-bath-skin-dry-there, trajectory: bathing, utterance: "Go harder at my elbow, the skin's dry there.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}}}
  - {id: vel-bath-water-dripping, trajectory: bathing, utterance: "Quicker please, the water's dripping on the floor.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
  # "too much" after a change takes it partly back; "still too much" after less asks for less again
  - id: hist-bath-still-too-much-lower
    trajectory: bathing
    history:
      - {utterance: "Less pressure please.", reply: "global:\n    force: 1/2.0\nI'll use less pressure."}
    utterance: "Still too much, lower it again."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: hist-scr-bit-much-rein
    trajectory: scratching
    history:
      - {utterance: "Speed up.", reply: "global:\n    velocity: 2.0\nI'll go faster."}
    utterance: "Hmm, a bit much, ease off a touch."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: hist-bath-too-much-down-slightly
    trajectory: bathing
    history:
      - {utterance: "Press firmer.", reply: "global:\n    force: 2.0\nI'll press more firmly."}
    utterance: "Too much, take it down slightly."
    expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}
  - id: hist-bath-other-way-keeps-place
    trajectory: bathing
    history:
      - {utterance: "Harder near my wrist.", reply: "left wrist:\n    force: 2.0\nI'll press harder around your wrist."}
    utterance: "No, the other way, gentler."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}
  # compound body landmark names: "shoulder blade", "nape of neck", "small of back"
  - {id: frc-ub-neck, trajectory: scenes/upper-back.yaml, utterance: "Gentler on my neck, please.",
     expect: {outcome: change, force: {at: {near: nape of neck}, factor: down, unchanged: {near: small of back}}}}
  - {id: pos-ub-away-neck, trajectory: scenes/upper-back.yaml, utterance: "Keep a bit further from my neck.",
     expect: {outcome: change, position: {at: {near: nape of neck}, away_from: nape of neck}}}
  - {id: vel-ub-shoulder-blade, trajectory: scenes/upper-back.yaml, utterance: "Slower over my left shoulder blade.",
     expect: {outcome: change, velocity: {at: {near: left shoulder blade}, factor: down, unchanged: [7]}}}
  - {id: multi-ub-sides, trajectory: scenes/upper-back.yaml, utterance: "Firmer on the left shoulder, lighter on the right one.",
     expect: {outcome: change, force: {at: [3], factor: up}}}
  - {id: multi-ub-sides-force-right, trajectory: scenes/upper-back.yaml, utterance: "Lighter on the right shoulder blade and firmer on the left.",
     expect: {outcome: change, force: {at: [5], factor: down}}}
  - {id: stage-ub-done-and-going, trajectory: scenes/upper-back.yaml, utterance: "When you're done and heading off, go faster.",
     expect: {outcome: change, velocity: {at: [9], factor: up, unchanged: [3, 4, 5, 6, 7]}}}
  # round nine, second batch: the back of the neck, the bottom of the back, strokes "down my arm"
  - {id: frc-ub-back-of-neck, trajectory: scenes/upper-back.yaml, utterance: "Go lighter round the back of my neck.",
     expect: {outcome: change, force: {at: {near: nape of neck}, factor: down, unchanged: {near: small of back}}}}
  - {id: asr-ub-back-of-nick, trajectory: scenes/upper-back.yaml, utterance: "go softer on the back of my nick",
     expect: {outcome: change, force: {at: {near: nape of neck}, factor: down, unchanged: {near: small of back}}}}
  - {id: vel-ub-base-of-back, trajectory: scenes/upper-back.yaml, utterance: "Slower at the base of my back.",
     expect: {outcome: change, velocity: {at: {near: small of back}, factor: down, unchanged: {near: nape of neck}}}}
  - {id: vel-bath-quick-down-arm, trajectory: bathing, utterance: "You're moving a bit quick down my arm.",
     expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}}
  - {id: asr-bath-jen-taller-elbow, trajectory: bathing, utterance: "much jen taller near my elbow",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  - {id: asr-tw-a-way-plate, trajectory: table-wiping, utterance: "stay a way from the plate",
     expect: {outcome: change, position: {at: {near: plate}, away_from: plate}}}
  - {id: stage-scr-careful-pull-away, trajectory: scratching, utterance: "Be careful as you pull away, no need to hurry.",
     expect: {outcome: change, velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6]}}}
  - {id: stage-bath-come-away, trajectory: bathing, utterance: "As you come away from my arm, go faster.",
     expect: {outcome: change, velocity: {at: [5, 9, 13, 17], factor: up, unchanged: [3, 4, 7, 8]}}}
  - {id: stage-feed-very-beginning-startles, trajectory: feeding, utterance: "Go slower at the very beginning, it startles me.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7]}}}
  - {id: clar-tw-sit-well, trajectory: table-wiping, utterance: "That doesn't sit well with me.", expect: {outcome: clarify}}
  - {id: frc-bath-bruises-easily, trajectory: bathing, utterance: "Gentler on my wrist, it bruises easily.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}}}
  # round nine, third batch
  - {id: frc-bath-dirt-not-coming-off, trajectory: bathing, utterance: "Scrub harder, the dirt isn't coming off.",
     expect: {outcome: change, force: {at: all, factor: up}}}
  - {id: multi-tw-closer-slower-there, trajectory: table-wiping, utterance: "Get closer to the laptop and go slower there.",
     expect: {outcome: change, position: {at: {near: laptop}, toward: laptop}, velocity: {at: {near: laptop}, factor: down, unchanged: {near: flower vase}}}}
  - {id: ign-bath-skin-getting-better, trajectory: bathing, utterance: "My nurse says my skin is getting better.", expect: {outcome: ignore}}
  - id: hist-tw-mostly-round
    trajectory: table-wiping
    history:
      - {utterance: "Something's off.", reply: "global:\n    clarification: true\nWhat would you like me to change?"}
      - {utterance: "It's pressing too hard.", reply: "global:\n    force: 1/2.0\nI'll use less pressure."}
    utterance: "Mainly around the vase."
    expect: {outcome: change, force: {at: {near: flower vase}, factor: down, unchanged: {near: laptop}}}
  - {id: imp-bath-put-cream, trajectory: bathing, utterance: "Put some more soap on my arm.", expect: {outcome: no_change}}
  - {id: pos-bath-lift-cm, trajectory: bathing, utterance: "Lift it about 3 cm higher.",
     expect: {outcome: change, position: {at: [1], direction: up}}}
  - {id: stage-scr-scratching-bit, trajectory: scratching, utterance: "Only the scratching bit should be quicker.",
     expect: {outcome: change, velocity: {at: [3, 4, 5, 6], factor: up, unchanged: [1, 2, 13, 14]}}}
  - {id: frc-bath-get-over-to, trajectory: bathing, utterance: "Ease off once you get over to my elbow.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  - {id: pos-bath-bony-part, trajectory: bathing, utterance: "Keep off the bony part of my wrist.",
     expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}}
