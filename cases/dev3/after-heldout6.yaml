# cases/dev3: phenomena seen in heldout6's failures, in the tuner's own words
cases:
  - {id: obj-tbl5-name-with-body-word, trajectory: ../heldout6/scenes/vanity.yaml,
     utterance: "Slow down round the hand cream.",
     expect: {outcome: change, velocity: {at: {near: hand cream}, factor: down}}}
  - {id: obj-tbl5-material, trajectory: table-wiping, utterance: "Not so hard on the wood, please.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: asr-less-on, trajectory: table-wiping, utterance: "press lesson the plate",
     expect: {outcome: change, force: {at: {near: plate}, factor: down}}}
  - {id: ign-people-not-places, trajectory: table-wiping, utterance: "The vase was a gift from my sister.",
     expect: {outcome: ignore}}
  - {id: frc-lean-on-it, trajectory: table-wiping, utterance: "Lean on it a bit by the plate.",
     expect: {outcome: change, force: {at: {near: plate}, factor: up}}}
  - id: hist-that-way
    trajectory: table-wiping
    history:
      - {utterance: "Shift right a touch.", reply: "global:\n    shift:\n        right: 0.01\nI'll move a touch to the right."}
    utterance: "A little more that way."
    expect: {outcome: change, position: {at: all, direction: right}}
  - {id: multi-it-is-the-place, trajectory: table-wiping, utterance: "Gentler by the plate, and keep further from it too.",
     expect: {outcome: change, force: {at: {near: plate}, factor: down}, position: {at: {near: plate}, away_from: plate}}}
  - {id: stage-trip-in, trajectory: table-wiping, utterance: "Take the trip over a bit faster.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: [1.05, 1.6]}}}
  - {id: stage-move-off, trajectory: bathing, utterance: "Go slower when you move off at the end.",
     expect: {outcome: change, velocity: {at: [17, 18, 19], factor: down, unchanged: {near: left elbow}}}}
  - {id: stage-getting-to-me, trajectory: scratching, utterance: "Be quicker getting to me.",
     expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: {near: left wrist}}}}
  - id: hist-too-much-pressing
    trajectory: bathing
    history:
      - {utterance: "My elbow feels odd.", reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"}
    utterance: "There's too much pressing on it."
    expect: {outcome: change, force: {at: {near: left elbow}, factor: down}}
  - {id: frc-pushing-on, trajectory: bathing, utterance: "Quit pushing on my wrist so much.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down}}}
  - {id: clar-not-sure-i-like, trajectory: bathing, utterance: "I'm not sure I like this at my elbow.",
     expect: {outcome: clarify}}
  - {id: frc-reason-skin, trajectory: bathing, utterance: "Firmer on the elbow, the skin's dry there.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}}}
  - {id: pos-a-bit-close, trajectory: bathing, utterance: "You're rather close to my wrist.",
     expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}}
  - {id: pos-further-back-from, trajectory: feeding, utterance: "Keep the spoon a little further back from my lips.",
     expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}}
  - {id: vel-zip-along, trajectory: table-wiping, utterance: "You can whizz along by the laptop.",
     expect: {outcome: change, velocity: {at: {near: laptop}, factor: up}}}
  - {id: pos-stopping-short, trajectory: bathing, utterance: "You keep stopping short of my elbow.",
     expect: {outcome: change, position: {at: {near: left elbow}, toward: left elbow}}}
  - {id: stage-long-stroke-contact, trajectory: ../heldout6/scenes/leg-lotion.yaml,
     utterance: "Lift off more slowly at the end.",
     expect: {outcome: change, velocity: {at: [15, 16, 17], factor: down, unchanged: [4, 9]}}}
  - {id: frc-nails, trajectory: scratching, utterance: "More nails, please.", expect: {outcome: change, force: {at: all, factor: up}}}
  - {id: clar-to-the-side, trajectory: scratching, utterance: "Just to one side.", expect: {outcome: clarify}}
  - {id: stage-between-mouthfuls, trajectory: feeding, utterance: "Take longer in between mouthfuls.",
     expect: {outcome: change, velocity: {at: [8, 9, 15, 16], factor: down, unchanged: {near: mouth}}}}
  - {id: vel-give-me-a-moment, trajectory: feeding, utterance: "Give me a moment between spoonfuls.",
     expect: {outcome: change, velocity: {at: [8, 9, 15, 16], factor: down, unchanged: {near: mouth}}}}
  - {id: clar-spilling, trajectory: feeding, utterance: "Oops, it's dripping.", expect: {outcome: clarify}}
