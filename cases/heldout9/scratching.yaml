# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Speed it up, it's barely doing anything.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-02
  trajectory: scratching
  utterance: Can you go at half the speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: vel-scr-03
  trajectory: scratching
  utterance: Slightly slower, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-scr-04
  trajectory: scratching
  utterance: Much quicker please, really go for it.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-scr-01
  trajectory: scratching
  utterance: Harder, it's not reaching the itch at all.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-02
  trajectory: scratching
  utterance: Ow, too rough, be gentler.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-03
  trajectory: scratching
  utterance: Just a smidge firmer than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-scr-04
  trajectory: scratching
  utterance: Could you scratch three times as hard?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 2.8
      - 3.1
- id: pos-scr-01
  trajectory: scratching
  utterance: Scratch a bit higher up my arm, that's where it itches.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: Don't go so close to my wrist, it's sore there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-03
  trajectory: scratching
  utterance: Get a little closer to my elbow with it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-01
  trajectory: scratching
  utterance: Go faster when you're leaving.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
        near: left wrist
- id: stage-scr-02
  trajectory: scratching
  utterance: Can you come in slower at the start?
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: left wrist
- id: multi-scr-01
  trajectory: scratching
  utterance: Harder and faster, it's still really itchy.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    velocity:
      at: all
      factor: up
- id: multi-scr-02
  trajectory: scratching
  utterance: Slower, and a bit further up towards my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Harder, please.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Ooh, a little less than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: Mm, not like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Further up my arm.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-01
  trajectory: scratching
  utterance: scratch a bit hard her
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-scr-02
  trajectory: scratching
  utterance: move up toward my elbows
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop it, that's enough now, thanks.
  expect:
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: Could you stop now please, it's gone.
  expect:
    outcome: stop
- id: stop-scr-03
  trajectory: scratching
  utterance: Can you stop going so slowly?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: clar-scr-01
  trajectory: scratching
  utterance: Not like that, love.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: It's sort of uncomfortable around my wrist.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: It's been itching all morning, the heat doesn't help.
  expect:
    outcome: ignore
- id: imp-scr-01
  trajectory: scratching
  utterance: Scratch my back instead, would you?
  expect:
    outcome: no_change
