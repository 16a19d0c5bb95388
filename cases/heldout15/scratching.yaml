# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: A wee bit quicker, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-scr-02
  trajectory: scratching
  utterance: Slow down loads, it's making me dizzy watching.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-scr-03
  trajectory: scratching
  utterance: Try it twenty percent slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.78
      - 0.86
- id: frc-scr-01
  trajectory: scratching
  utterance: Dig in harder, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-02
  trajectory: scratching
  utterance: That's scratching a bit too hard, ease off slightly.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-scr-03
  trajectory: scratching
  utterance: Give it double the pressure, would you.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: pos-scr-01
  trajectory: scratching
  utterance: The itchy spot is further up, more toward my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: Not right on the wrist, keep off it a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-03
  trajectory: scratching
  utterance: Go a little higher up my arm.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-01
  trajectory: scratching
  utterance: Be quicker coming over to me, the scratching bit is fine.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
- id: stage-scr-02
  trajectory: scratching
  utterance: Slower as you go off afterwards.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
- id: multi-scr-01
  trajectory: scratching
  utterance: Harder and faster, it's really itchy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: multi-scr-02
  trajectory: scratching
  utterance: Slow down a little and move up toward the elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Other way, I said.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: Slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Yes, and a tiny bit more again.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-scr-03
  trajectory: scratching
  history:
  - utterance: It feels odd.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scr-01
  trajectory: scratching
  utterance: scratch by my risk a bit softer
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: asr-scr-02
  trajectory: scratching
  utterance: could you go slow were please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-01
  trajectory: scratching
  utterance: Okay stop.
  expect:
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: Stop, stop, that's really sore now!
  expect:
    outcome: stop
- id: stop-scr-03
  trajectory: scratching
  utterance: Could you please stop.
  expect:
    outcome: stop
- id: stop-scr-04
  trajectory: scratching
  utterance: Stop going back and forth so fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-scr-01
  trajectory: scratching
  utterance: Nah, that's not really hitting the spot.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: Eh, funny feeling there.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: Reckon it'll rain this afternoon?
  expect:
    outcome: ignore
- id: imp-scr-01
  trajectory: scratching
  utterance: Can you scratch my left ankle while you're at it?
  expect:
    outcome: no_change
