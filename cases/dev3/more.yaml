# cases/dev3: more round-four tuning cases (superlatives, ASR-written "its", dwell time, reach)
cases:
  - {id: vel-superlative, trajectory: bathing, utterance: "Go fastest.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
  - {id: frc-superlative, trajectory: scratching, utterance: "Lightest touch possible.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: asr-its-to-quick, trajectory: bathing, utterance: "Its to quick.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: asr-pressure-s-to-high, trajectory: scratching, utterance: "Pressure's to high.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: vel-fraction, trajectory: bathing, utterance: "A fraction slower.",
     expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}}
  - {id: vel-scoop, trajectory: feeding, utterance: "Slower when you scoop.",
     expect: {outcome: change, velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}}}
  - {id: vel-dwell-mouth, trajectory: feeding, utterance: "Don't wait so long at my mouth.",
     expect: {outcome: change, velocity: {at: {near: mouth}, factor: up, unchanged: {near: bowl}}}}
  - {id: pos-lean-forward, trajectory: feeding, utterance: "I have to lean forward to get the food.",
     expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}}
  - {id: ign-toilet, trajectory: feeding, utterance: "I have to go to the toilet later.",
     expect: {outcome: no_change}}
  - {id: obj-ctr2-hob, trajectory: ../scenes/kitchen-counter.yaml, utterance: "Keep away from the hob.",
     expect: {outcome: change, position: {at: {near: stove}, away_from: stove}}}
  - {id: obj-ctr2-missed-by, trajectory: ../scenes/kitchen-counter.yaml,
     utterance: "You've missed a spot near the sink.",
     expect: {outcome: change, position: {at: {near: sink}, toward: sink}}}
  - {id: obj-ctr2-missed, trajectory: ../scenes/kitchen-counter.yaml, utterance: "You missed a bit.",
     expect: {outcome: clarify}}
  - id: hist-correct-direction
    trajectory: bathing
    history:
      - {utterance: "Faster.", reply: "global:\n    velocity: 2.0\nI'm going faster."}
    utterance: "No, I meant slower."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: hist-correct-place
    trajectory: bathing
    history:
      - {utterance: "Faster at my wrist.", reply: "left wrist:\n    velocity: 2.0\nI'll go faster at your wrist."}
    utterance: "Not my wrist, my elbow."
    expect: {outcome: change, velocity: {at: {near: left elbow}, factor: up}}  # the wrist goes back
  - id: hist-correct-place-sorry
    trajectory: bathing
    history:
      - {utterance: "Gentler near the elbow.", reply: "left elbow:\n    force: 1/2.0\nI'll be gentler near your elbow."}
    utterance: "Sorry, I meant the wrist."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down}}  # the elbow goes back
  - id: hist-implicit-away
    trajectory: bathing
    history:
      - {utterance: "Closer to my elbow.", reply: "left elbow:\n    attract: 2.0\nI'll move closer to your elbow."}
    utterance: "Back off a bit."
    expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}
  - {id: obj-tbl3-cm-left, trajectory: table-wiping, utterance: "Move 3 centimetres to the left.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: obj-tbl3-mm, trajectory: table-wiping, utterance: "Move 2 mm left.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: obj-tbl3-quarter-speed, trajectory: bathing, utterance: "Quarter speed.",
     expect: {outcome: change, velocity: {at: all, factor: [0.3, 0.5]}}}
