# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: obj-vet-vel-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Could you go a bit quicker? We've got a full waiting room.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-vet-vel-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Slow right down, you're flinging disinfectant everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: obj-vet-vel-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Take it more slowly round the kidney dish, it tips over ever so easily.
  expect:
    outcome: change
    velocity:
      at: {near: kidney dish}
      factor: down
      unchanged: [3, 4, 6, 7, 8, 9, 10, 14, 15, 16, 18, 19, 20]
- id: obj-vet-vel-04
  trajectory: scenes/vet-exam-table.yaml
  utterance: You can speed up by about twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-vet-frc-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Scrub a bit harder, there's dried fur stuck on.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-vet-frc-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Ease off by the gloves or you'll squash the box.
  expect:
    outcome: change
    force:
      at: {near: box of gloves}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 17, 18, 19, 20]
- id: obj-vet-frc-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Press down properly, it needs a good firm wipe for the disinfectant to work.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-vet-pos-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Get in closer to the sharps bin, there's a sticky patch right next to it.
  expect:
    outcome: change
    position:
      at: {near: sharps bin}
      toward: sharps bin
- id: obj-vet-pos-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Keep well clear of the spray bottle, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at: {near: spray bottle}
      away_from: spray bottle
- id: obj-vet-pos-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Move over to the left a little.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
      direction: left
- id: obj-vet-pos-04
  trajectory: scenes/vet-exam-table.yaml
  utterance: Can you reach further forward? You're missing the far edge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
      direction: forward
- id: obj-vet-pos-05
  trajectory: scenes/vet-exam-table.yaml
  utterance: Not so close to the paper towels, you'll get them soaking wet.
  expect:
    outcome: change
    position:
      at: {near: paper towel roll}
      away_from: paper towel roll
- id: obj-vet-pos-06
  trajectory: scenes/vet-exam-table.yaml
  utterance: Pull it back towards me a touch, you're going too far across.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
      direction: back
- id: obj-vet-stage-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: When you first come over, come in slower, the cat's a bit jumpy.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-vet-stage-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Once you've finished the table you can zip back to your spot a lot quicker.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-vet-multi-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Slower and a bit gentler please, the table's just been resurfaced.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-vet-multi-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Give it some more elbow grease by the treat jar and speed the whole thing up.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: treat jar}
      factor: up
      unchanged: [3, 4, 5, 9, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-vet-multi-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Steer clear of the sharps bin and slow down while you're at it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: sharps bin}
      away_from: sharps bin
- id: obj-vet-hist-01
  trajectory: scenes/vet-exam-table.yaml
  history:
  - {utterance: Go a little faster., reply: "global:\n    velocity: 1.3\nI'm going a little faster."}
  utterance: Go on, a touch faster than that even.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-vet-hist-02
  trajectory: scenes/vet-exam-table.yaml
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Hmm, actually, can you go back to how hard you were pressing before?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.62]
- id: obj-vet-hist-03
  trajectory: scenes/vet-exam-table.yaml
  history:
  - {utterance: Shift over to the left a bit., reply: "global:\n    shift:\n        left: 0.03\nI'm shifting a little to the\
      \ left."}
  utterance: Wrong direction, go the opposite way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-vet-hist-04
  trajectory: scenes/vet-exam-table.yaml
  history:
  - {utterance: 'Hmm, that''s not great round the dish.', reply: "global:\n    clarification: true\nWhat would you like me\
      \ to change near the kidney dish?"}
  utterance: It's the pressure, you're bearing down on it like mad.
  expect:
    outcome: change
    force:
      at: {near: kidney dish}
      factor: down
      unchanged: [3, 4, 6, 7, 8, 9, 10, 14, 15, 16, 18, 19, 20]
- id: obj-vet-asr-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: go slow were around the sharp spin
  expect:
    outcome: change
    velocity:
      at: {near: sharps bin}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 12, 13, 14, 15, 16, 20]
- id: obj-vet-asr-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: can you press hard her on the table
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-vet-asr-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: stay away from the kidney fish
  expect:
    outcome: change
    position:
      at: {near: kidney dish}
      away_from: kidney dish
- id: obj-vet-asr-04
  trajectory: scenes/vet-exam-table.yaml
  utterance: be gentle or by the tree jar
  expect:
    outcome: change
    force:
      at: {near: treat jar}
      factor: down
      unchanged: [3, 4, 5, 9, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-vet-stop-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Stop! The dog's got its paw up on the table.
  expect: {outcome: stop}
- id: obj-vet-stop-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Whoa whoa, stop now.
  expect: {outcome: stop}
- id: obj-vet-stop-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Stop scrubbing so hard next to the spray bottle.
  expect:
    outcome: change
    force:
      at: {near: spray bottle}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
- id: obj-vet-clar-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Erm, I'm not convinced by that.
  expect: {outcome: clarify}
- id: obj-vet-clar-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: That's not how Sandra does it.
  expect: {outcome: clarify}
- id: obj-vet-clar-03
  trajectory: scenes/vet-exam-table.yaml
  utterance: Something's a bit off near the box of gloves.
  expect: {outcome: clarify}
- id: obj-vet-ign-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Can somebody grab the next patient's notes from reception?
  expect: {outcome: ignore}
- id: obj-vet-ign-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Poor little thing, she's been so brave today.
  expect: {outcome: ignore}
- id: obj-vet-imp-01
  trajectory: scenes/vet-exam-table.yaml
  utterance: Give the computer keyboard a wipe while you're over there.
  expect: {outcome: no_change}
- id: obj-vet-imp-02
  trajectory: scenes/vet-exam-table.yaml
  utterance: Keep away from the microscope, it's only just been calibrated.
  expect: {outcome: no_change}
