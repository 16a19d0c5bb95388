# cases/dev3: phenomena seen in heldout5's failures, in the tuner's own words
cases:
  - {id: frc-back-region, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "Gentler on my upper back, please.",
     expect: {outcome: change, force: {at: [4, 9], factor: down, unchanged: {near: lower back}}}}
  - {id: pos-small-of-back, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "Lower, into the small of my back.",
     expect: {outcome: change, position: {at: {near: lower back}, toward: lower back}}}
  - {id: frc-back-task-word, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "Press harder on my back.",
     expect: {outcome: change, force: {at: all, factor: up}}}
  - {id: frc-back-of-neck, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "Lighter at the back of my neck.",
     expect: {outcome: change, force: {at: {near: neck}, factor: down, unchanged: {near: lower back}}}}
  - {id: stage-nice-and, trajectory: bathing, utterance: "When you're done, pull away nice and slowly.",
     expect: {outcome: change, velocity: {at: [17, 18, 19], factor: down, unchanged: {near: left wrist}}}}
  - {id: asr-next-neck, trajectory: ../heldout5/scenes/back-washing.yaml, utterance: "softer on my next",
     expect: {outcome: change, force: {at: {near: neck}, factor: down}}}
  - {id: frc-dig-into, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "You're digging into my shoulder.", expect: {outcome: change, force: {at: {near: left shoulder}, factor: down}}}
  - {id: frc-reason-there, trajectory: bathing, utterance: "My elbow's sore, gentler there please.",
     expect: {outcome: change, force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}}}
  - {id: vel-reason-tender-there, trajectory: bathing, utterance: "Faster at my wrist, it's not sore there.",
     expect: {outcome: change, velocity: {at: {near: left wrist}, factor: up}}}
  - {id: pos-shift-over-body, trajectory: ../heldout5/scenes/back-washing.yaml, utterance: "Move over to the left.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: vel-other-subject-weak, trajectory: ../heldout5/scenes/back-washing.yaml,
     utterance: "A bit quicker please, the water is getting cold on my skin.",
     expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}}
  - {id: frc-proper-scrub, trajectory: table-wiping, utterance: "Give the plate area a good scrub.",
     expect: {outcome: change, force: {at: {near: plate}, factor: up}}}
  - {id: frc-press-it-in, trajectory: feeding, utterance: "Don't push the spoon in so hard.",
     expect: {outcome: change, force: {at: {near: mouth}, factor: down}}}
  - {id: asr-little-quicker, trajectory: scratching, utterance: "little fast her",
     expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}}
  - {id: ign-keep-going-fresh, trajectory: bathing, utterance: "Carry on, you're doing fine.", expect: {outcome: ignore}}
  - {id: imp-more-on-spoon, trajectory: feeding, utterance: "Load more food onto the spoon.",
     expect: {outcome: no_change}}
  - id: hist-them
    trajectory: table-wiping
    history:
      - {utterance: "Something's wrong near the flowers.", reply: "global:\n    clarification: true\nWhat would you like me to change near the flowers?"}
    utterance: "Keep further from them."
    expect: {outcome: change, position: {at: {closest: flower vase, count: 1}, away_from: flower vase}}
  - id: hist-bring-it-down
    trajectory: table-wiping
    history:
      - {utterance: "A lot faster.", reply: "global:\n    velocity: 2.5\nI'll go a lot faster."}
    utterance: "That's too much, take it back down a little."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - {id: asr-slowdown, trajectory: table-wiping, utterance: "slowdown by the vase",
     expect: {outcome: change, velocity: {at: {near: flower vase}, factor: down}}}
  - {id: ign-general-plural, trajectory: bathing, utterance: "Those hospital gowns are always so scratchy.",
     expect: {outcome: ignore}}
  - {id: vel-easy-speed-talk, trajectory: table-wiping, utterance: "Go easy near the laptop, you're zooming past it.",
     expect: {outcome: change, velocity: {at: {near: laptop}, factor: down}}}
  - {id: imp-turn-x-down, trajectory: bathing, utterance: "Could you turn the bedroom radio down?",
     expect: {outcome: no_change}}
  - {id: pos-not-right-on, trajectory: bathing, utterance: "Not right on the elbow, please.",
     expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}}
  - {id: clar-not-where, trajectory: scratching, utterance: "That's not exactly where I meant.", expect: {outcome: clarify}}
  - {id: clar-not-sure-that, trajectory: bathing, utterance: "I'm not sure that's helping.", expect: {outcome: clarify}}
  - {id: ign-visitor-at-door, trajectory: scratching, utterance: "Oh, that's my son at the window.", expect: {outcome: ignore}}
  - {id: frc-landing, trajectory: bathing, utterance: "Softer each time the cloth comes down onto me.",
     expect: {outcome: change, force: {at: [3, 7, 11, 15], factor: down}}}
  - {id: frc-first-pass, trajectory: bathing, utterance: "Press lighter during the very first stroke.",
     expect: {outcome: change, force: {at: [3, 4], factor: down, unchanged: [15, 16]}}}
  - {id: vel-final-pass, trajectory: bathing, utterance: "Go slower on the last pass.",
     expect: {outcome: change, velocity: {at: [15, 16], factor: down, unchanged: [3, 4]}}}
