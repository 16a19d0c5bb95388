# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: obj-art-vel-01
  trajectory: scenes/art-room-table.yaml
  utterance: "You're going like the clappers, slow it down."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-art-vel-02
  trajectory: scenes/art-room-table.yaml
  utterance: "Can you whip round a bit faster? The kids are back in ten minutes."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-art-vel-03
  trajectory: scenes/art-room-table.yaml
  utterance: "Take it nice and slow past the water jar, it tips over if you look at it."
  expect:
    outcome: change
    velocity:
      at:
        near: water jar
      factor: down
      unchanged: [4, 10, 11, 17, 18, 26, 27]
- id: obj-art-vel-04
  trajectory: scenes/art-room-table.yaml
  utterance: "Three times as fast, please, we haven't got all day."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.4, 3.0]
- id: obj-art-frc-01
  trajectory: scenes/art-room-table.yaml
  utterance: "That dried paint's not budging, you'll need to push much harder."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-art-frc-02
  trajectory: scenes/art-room-table.yaml
  utterance: Go easy on the pressure near the scissors.
  expect:
    outcome: change
    force:
      at:
        near: scissors
      factor: down
      unchanged: [4, 5, 9, 10, 23, 24, 26, 27]
- id: obj-art-frc-03
  trajectory: scenes/art-room-table.yaml
  utterance: "Can you use, like, twenty percent less force?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.75, 0.85]
- id: obj-art-pos-01
  trajectory: scenes/art-room-table.yaml
  utterance: "Get in closer round the paint pots, there's splodges all round them."
  expect:
    outcome: change
    position:
      at:
        near: paint pots
      toward: paint pots
- id: obj-art-pos-02
  trajectory: scenes/art-room-table.yaml
  utterance: "Not so near the drying rack, the paintings are still wet."
  expect:
    outcome: change
    position:
      at:
        near: drying rack
      away_from: drying rack
- id: obj-art-pos-03
  trajectory: scenes/art-room-table.yaml
  utterance: "Reach a bit further forward, you're missing the far side."
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-art-pos-04
  trajectory: scenes/art-room-table.yaml
  utterance: "The whole path's sitting a touch too high, bring it lower."
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-art-pos-05
  trajectory: scenes/art-room-table.yaml
  utterance: Shift it all over to the left by a couple of centimetres.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-art-pos-06
  trajectory: scenes/art-room-table.yaml
  utterance: "A little more to the right, you keep missing the edge."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-art-stage-01
  trajectory: scenes/art-room-table.yaml
  utterance: "On the way back to your dock, no need to dawdle."
  expect:
    outcome: change
    velocity:
      at: [30, 31, 32]
      factor: up
      unchanged: &id001 [5, 8, 12, 16, 20, 24, 28]
- id: obj-art-stage-02
  trajectory: scenes/art-room-table.yaml
  utterance: "Approach the table more slowly, you made the children jump."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-art-multi-01
  trajectory: scenes/art-room-table.yaml
  utterance: "A bit quicker, and not so heavy-handed."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: all
      factor: down
- id: obj-art-multi-02
  trajectory: scenes/art-room-table.yaml
  utterance: Scrub harder by the glue sticks and keep away from the pencil tin.
  expect:
    outcome: change
    force:
      at:
        near: glue sticks
      factor: up
      unchanged: [9, 10, 18, 19, 26, 27]
    position:
      at:
        near: pencil tin
      away_from: pencil tin
- id: obj-art-multi-03
  trajectory: scenes/art-room-table.yaml
  utterance: Slow down and move a bit to the left.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at: all
      direction: left
- id: obj-art-hist-01
  trajectory: scenes/art-room-table.yaml
  history:
  - utterance: Lighter near the paint pots.
    reply: "paint pots:\n    force: 1/2.0\nI'll press more lightly near the paint pots."
  utterance: "Still too heavy there, even lighter than that please."
  expect:
    outcome: change
    force:
      at:
        near: paint pots
      factor: down
      unchanged: [5, 6, 17, 18, 23, 24]
- id: obj-art-hist-02
  trajectory: scenes/art-room-table.yaml
  history:
  - utterance: "It's not right round the water jar."
    reply: "global:\n    clarification: true\nWhat would you like me to change near the water jar?"
  utterance: "Well, you're rushing past it a bit, it wobbles."
  expect:
    outcome: change
    velocity:
      at:
        near: water jar
      factor: down
      unchanged: [4, 10, 11, 17, 18, 26, 27]
- id: obj-art-hist-03
  trajectory: scenes/art-room-table.yaml
  history:
  - utterance: Move further forward.
    reply: "global:\n    shift:\n        forward: 0.03\nI'm moving further forward."
  utterance: "Ooh, that's overshooting now, undo that last bit."
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-art-hist-04
  trajectory: scenes/art-room-table.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: "Hmm, that's a bit too nippy now, knock it back a little."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-art-asr-01
  trajectory: scenes/art-room-table.yaml
  utterance: be more jen tell round the glue sticks
  expect:
    outcome: change
    force:
      at:
        near: glue sticks
      factor: down
      unchanged: [9, 10, 18, 19, 26, 27]
- id: obj-art-asr-02
  trajectory: scenes/art-room-table.yaml
  utterance: keep away from the sisters please
  expect:
    outcome: change
    position:
      at:
        near: scissors
      away_from: scissors
- id: obj-art-asr-03
  trajectory: scenes/art-room-table.yaml
  utterance: slow down buy the pencil ten
  expect:
    outcome: change
    velocity:
      at:
        near: pencil tin
      factor: down
      unchanged: [4, 5, 6, 7, 18, 19, 28]
- id: obj-art-asr-04
  trajectory: scenes/art-room-table.yaml
  utterance: press harder on the pain pots
  expect:
    outcome: change
    force:
      at:
        near: paint pots
      factor: up
      unchanged: [5, 6, 17, 18, 23, 24]
- id: obj-art-stop-01
  trajectory: scenes/art-room-table.yaml
  utterance: "Stop, stop, there's a child's hand on the table!"
  expect: &id002
    outcome: stop
- id: obj-art-stop-02
  trajectory: scenes/art-room-table.yaml
  utterance: Please stop for a moment.
  expect: *id002
- id: obj-art-stop-03
  trajectory: scenes/art-room-table.yaml
  utterance: "Can you stop bumping into the water jar every time?"
  expect:
    outcome: change
    position:
      at:
        near: water jar
      away_from: water jar
- id: obj-art-clar-01
  trajectory: scenes/art-room-table.yaml
  utterance: "Ooh, no, I don't like that."
  expect: &id003
    outcome: clarify
- id: obj-art-clar-02
  trajectory: scenes/art-room-table.yaml
  utterance: "That's not quite working by the paint pots."
  expect: *id003
- id: obj-art-clar-03
  trajectory: scenes/art-room-table.yaml
  utterance: "I reckon there's a better way of doing that, you know."
  expect: *id003
- id: obj-art-ign-01
  trajectory: scenes/art-room-table.yaml
  utterance: "Year Four made a right mess of this one, didn't they."
  expect: &id004
    outcome: ignore
- id: obj-art-ign-02
  trajectory: scenes/art-room-table.yaml
  utterance: "Mrs Patel, did you want the paintbrushes left soaking?"
  expect: *id004
- id: obj-art-imp-01
  trajectory: scenes/art-room-table.yaml
  utterance: Go slower near the stapler.
  expect: &id005
    outcome: no_change
- id: obj-art-imp-02
  trajectory: scenes/art-room-table.yaml
  utterance: Press harder on the glitter tub.
  expect: *id005
