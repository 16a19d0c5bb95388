# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: obj-bed-vel-01
  trajectory: scenes/bed.yaml
  utterance: Can you go a wee bit slower, love?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-bed-vel-02
  trajectory: scenes/bed.yaml
  utterance: Slow right down when you pass my water jug, I don't want it knocked over.
  expect:
    outcome: change
    velocity:
      at:
        near: water jug
      factor: down
      unchanged:
        near: tissue box
- id: obj-bed-vel-03
  trajectory: scenes/bed.yaml
  utterance: Go a bit quicker near the tissues.
  expect:
    outcome: change
    velocity:
      at:
        near: tissue box
      factor: up
      unchanged:
        near: water jug
- id: obj-bed-vel-04
  trajectory: scenes/bed.yaml
  utterance: You're dawdling, pick up the pace.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bed-vel-05
  trajectory: scenes/bed.yaml
  utterance: Could you do it at half the speed you're going now?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-bed-frc-01
  trajectory: scenes/bed.yaml
  utterance: That's too hard on the table, it's rattling.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bed-frc-02
  trajectory: scenes/bed.yaml
  utterance: Rub a little firmer, there's a sticky ring from the juice.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-bed-frc-03
  trajectory: scenes/bed.yaml
  utterance: Lighter round the reading glasses, please.
  expect:
    outcome: change
    force:
      at:
        near: reading glasses
      factor: down
      unchanged:
        near: tissue box
- id: obj-bed-frc-04
  trajectory: scenes/bed.yaml
  utterance: Give it a proper scrub by the pill cup, there's medicine spilt there.
  expect:
    outcome: change
    force:
      at:
        near: pill cup
      factor: up
      unchanged:
        near: water jug
- id: obj-bed-pos-01
  trajectory: scenes/bed.yaml
  utterance: Don't go so near my glasses.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-bed-pos-02
  trajectory: scenes/bed.yaml
  utterance: Come in closer to the call button, you're missing a bit.
  expect:
    outcome: change
    position:
      at:
        near: call button
      toward: call button
- id: obj-bed-pos-03
  trajectory: scenes/bed.yaml
  utterance: Move over to the right a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-bed-pos-04
  trajectory: scenes/bed.yaml
  utterance: Bit further back towards me.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-bed-pos-05
  trajectory: scenes/bed.yaml
  utterance: Give the water jug a wider berth.
  expect:
    outcome: change
    position:
      at:
        near: water jug
      away_from: water jug
- id: obj-bed-pos-06
  trajectory: scenes/bed.yaml
  utterance: Lift up a little, you're catching the edge.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-bed-stage-01
  trajectory: scenes/bed.yaml
  utterance: Come in a bit slower at the start, please.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-bed-stage-02
  trajectory: scenes/bed.yaml
  utterance: When you're done you can head back faster.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-bed-stage-03
  trajectory: scenes/bed.yaml
  utterance: Slow down on your way out, you nearly clipped the bed rail.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-bed-multi-01
  trajectory: scenes/bed.yaml
  utterance: Faster, and not so hard.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: down
- id: obj-bed-multi-02
  trajectory: scenes/bed.yaml
  utterance: Slow down near the water jug and keep away from the pill cup.
  expect:
    outcome: change
    velocity:
      at:
        near: water jug
      factor: down
      unchanged:
        near: tissue box
    position:
      at:
        near: pill cup
      away_from: pill cup
- id: obj-bed-multi-03
  trajectory: scenes/bed.yaml
  utterance: Lighter by the tissue box, and a bit further to my left.
  expect:
    outcome: change
    force:
      at:
        near: tissue box
      factor: down
      unchanged:
        near: water jug
    position:
      at: all
      direction: left
- id: obj-bed-hist-01
  trajectory: scenes/bed.yaml
  history:
  - utterance: Be gentler near the call button.
    reply: "call button:\n    force: 1/2.0\nI'll be gentler near the call button."
  utterance: A little more gentle still.
  expect:
    outcome: change
    force:
      at:
        near: call button
      factor: down
      unchanged:
        near: water jug
- id: obj-bed-hist-02
  trajectory: scenes/bed.yaml
  history:
  - utterance: Go a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: A bit more that way.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-bed-hist-03
  trajectory: scenes/bed.yaml
  history:
  - utterance: It's not right by the glasses.
    reply: "global:\n    clarification: true\nWhat would you like me to change by your glasses?"
  utterance: You're too close to them.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-bed-hist-04
  trajectory: scenes/bed.yaml
  history:
  - utterance: Speed up a lot.
    reply: "global:\n    velocity: 2.5\nI'm going a lot faster."
  utterance: Too much, bring it back down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-bed-hist-05
  trajectory: scenes/bed.yaml
  history:
  - utterance: Press harder by the water jug.
    reply: "water jug:\n    force: 2.0\nI'm pressing harder by the water jug."
  utterance: Sorry, not the jug, the tissue box.
  expect:
    outcome: change
    force:
      at:
        near: tissue box
      factor: up
- id: obj-bed-asr-01
  trajectory: scenes/bed.yaml
  utterance: slowdown near the peel cup
  expect:
    outcome: change
    velocity:
      at:
        near: pill cup
      factor: down
      unchanged:
        near: water jug
- id: obj-bed-asr-02
  trajectory: scenes/bed.yaml
  utterance: be jen tell round the reading glasses
  expect:
    outcome: change
    force:
      at:
        near: reading glasses
      factor: down
      unchanged:
        near: tissue box
- id: obj-bed-asr-03
  trajectory: scenes/bed.yaml
  utterance: keep away from the water judge
  expect:
    outcome: change
    position:
      at:
        near: water jug
      away_from: water jug
- id: obj-bed-asr-04
  trajectory: scenes/bed.yaml
  utterance: can you go fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bed-asr-05
  trajectory: scenes/bed.yaml
  utterance: press harder by the issue box
  expect:
    outcome: change
    force:
      at:
        near: tissue box
      factor: up
      unchanged:
        near: water jug
- id: obj-bed-stop-01
  trajectory: scenes/bed.yaml
  utterance: Stop, please, you've knocked my cup.
  expect: &id001
    outcome: stop
- id: obj-bed-stop-02
  trajectory: scenes/bed.yaml
  utterance: Nurse! Stop it, stop!
  expect: *id001
- id: obj-bed-stop-03
  trajectory: scenes/bed.yaml
  utterance: Stop moving, I need to sit up.
  expect: *id001
- id: obj-bed-stop-04
  trajectory: scenes/bed.yaml
  utterance: Stop rubbing so hard by the pill cup.
  expect:
    outcome: change
    force:
      at:
        near: pill cup
      factor: down
      unchanged:
        near: water jug
- id: obj-bed-stop-05
  trajectory: scenes/bed.yaml
  utterance: You can stop going so slowly now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bed-clar-01
  trajectory: scenes/bed.yaml
  utterance: Ooh, I don't like that.
  expect: &id002
    outcome: clarify
- id: obj-bed-clar-02
  trajectory: scenes/bed.yaml
  utterance: That's not right by the water jug.
  expect: *id002
- id: obj-bed-ign-01
  trajectory: scenes/bed.yaml
  utterance: What time is the doctor coming round?
  expect: &id003
    outcome: ignore
- id: obj-bed-ign-02
  trajectory: scenes/bed.yaml
  utterance: These hospital beds are terribly uncomfortable.
  expect: *id003
- id: obj-bed-imp-01
  trajectory: scenes/bed.yaml
  utterance: Mind the flowers my grandson brought.
  expect: &id004
    outcome: no_change
- id: obj-bed-imp-02
  trajectory: scenes/bed.yaml
  utterance: Can you wipe the telly screen next?
  expect: *id004
- id: obj-bed-imp-03
  trajectory: scenes/bed.yaml
  utterance: Move the pill cup out of the way first.
  expect: *id004
