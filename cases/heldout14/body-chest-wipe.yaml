# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
- id: vel-chest-whizz-01
  trajectory: scenes/chest-wipe.yaml
  utterance: You're whizzing across my chest, can you slow it right down?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-chest-touch-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Could you go just a touch quicker, dear?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-chest-half-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Take it half as fast, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: vel-chest-middle-04
  trajectory: scenes/chest-wipe.yaml
  utterance: Go slower when you go down the middle of my chest.
  expect:
    outcome: change
    velocity:
      at:
        near: breastbone
      factor: down
      unchanged:
        near: left collarbone
- id: frc-chest-hardly-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Bit harder, I can hardly feel the flannel.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-chest-tender-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Ever so gently on my breastbone, it's tender there.
  expect:
    outcome: change
    force:
      at:
        near: breastbone
      factor: down
      unchanged:
        near: left collarbone
- id: frc-chest-far-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Goodness, you're pressing far too hard on me.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-chest-right-04
  trajectory: scenes/chest-wipe.yaml
  utterance: Firmer on my right collarbone, please.
  expect:
    outcome: change
    force:
      at:
        near: right collarbone
      factor: up
      unchanged:
        near: left collarbone
- id: pos-chest-shoulder-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Can you come out a bit further toward my left shoulder?
  expect:
    outcome: change
    position:
      at:
        near: left collarbone
      toward: left shoulder
- id: pos-chest-bb-away-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Could you not come so close to my breastbone?
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      away_from: breastbone
- id: pos-chest-higher-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Wipe a smidge higher up, love.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: pos-chest-left-04
  trajectory: scenes/chest-wipe.yaml
  utterance: Shift over to my left a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-chest-lower-05
  trajectory: scenes/chest-wipe.yaml
  utterance: Can you go a bit lower down my chest?
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: stage-chest-approach-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Come in a bit more slowly when you first start, that made me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 18
      - 19
- id: stage-chest-leave-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Once you've finished, you can whip away quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
- id: stage-chest-approach-fast-03
  trajectory: scenes/chest-wipe.yaml
  utterance: You can come in faster at the beginning, I'm ready for it.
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
      - 18
      - 19
- id: multi-chest-easier-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Slow down and go a little easier with the pressure.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-chest-quick-bb-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Quicker overall, but softer on my breastbone.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: breastbone
      factor: down
      unchanged:
        near: left collarbone
- id: multi-chest-firm-right-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Press firmer and move a bit over to my right.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at: all
      direction: right
- id: hist-chest-more-01
  trajectory: scenes/chest-wipe.yaml
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Hmm, a little more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-chest-meant-right-02
  trajectory: scenes/chest-wipe.yaml
  history:
  - utterance: Be gentler on my left collarbone.
    reply: "left collarbone:\n    force: 1/2.0\nI'll be gentler on your left collarbone."
  utterance: Sorry, I meant the right one.
  expect:
    outcome: change
    force:
      at:
        near: right collarbone
      factor: down
- id: hist-chest-otherway-03
  trajectory: scenes/chest-wipe.yaml
  history:
  - utterance: Move a bit to my left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
  utterance: Too far, go back the other way a little.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-chest-forget-04
  trajectory: scenes/chest-wipe.yaml
  history:
  - utterance: Stay away from my breastbone.
    reply: "breastbone:\n    attract: 1/2.0\nI'll keep away from your breastbone."
  utterance: Oh, forget that, it was fine the way it was.
  expect:
    outcome: change
    position:
      at:
        closest: breastbone
        count: 4
      toward: breastbone
- id: hist-chest-clarify-05
  trajectory: scenes/chest-wipe.yaml
  history:
  - utterance: Ooh, that's funny.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just too rough across my collarbones.
  expect:
    outcome: change
    force:
      at:
        near: left collarbone
      factor: down
      unchanged:
      - 8
      - 16
- id: asr-chest-collar-01
  trajectory: scenes/chest-wipe.yaml
  utterance: slow her across my collar bones please
  expect:
    outcome: change
    velocity:
      at:
        near: left collarbone
      factor: down
      unchanged:
      - 8
      - 16
  note: 'ASR: slower, collarbones'
- id: asr-chest-breast-02
  trajectory: scenes/chest-wipe.yaml
  utterance: press hard her on the breast bone
  expect:
    outcome: change
    force:
      at:
        near: breastbone
      factor: up
      unchanged:
        near: left collarbone
  note: 'ASR: harder, breastbone'
- id: asr-chest-lift-03
  trajectory: scenes/chest-wipe.yaml
  utterance: can you go a bit more to the lift
  expect:
    outcome: change
    position:
      at: all
      direction: left
  note: 'ASR: left'
- id: asr-chest-tofast-04
  trajectory: scenes/chest-wipe.yaml
  utterance: your going to fast for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: 'ASR: too fast'
- id: stop-chest-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Stop, please, I need to cough.
  expect:
    outcome: stop
- id: stop-chest-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Whoa, whoa, stop that.
  expect:
    outcome: stop
- id: stop-chest-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Can you stop for a moment? My nose is running.
  expect:
    outcome: stop
- id: stop-chest-notstop-04
  trajectory: scenes/chest-wipe.yaml
  utterance: Stop dragging it along so slowly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-chest-notstop-05
  trajectory: scenes/chest-wipe.yaml
  utterance: I'll tell you when I want you to stop.
  expect:
    outcome: no_change
- id: clar-chest-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Hmm, that's not how the nurse does it.
  expect:
    outcome: clarify
- id: clar-chest-right-02
  trajectory: scenes/chest-wipe.yaml
  utterance: It feels a bit odd round my right collarbone.
  expect:
    outcome: clarify
- id: clar-chest-03
  trajectory: scenes/chest-wipe.yaml
  utterance: Oh, I'm not keen on that at all.
  expect:
    outcome: clarify
- id: ign-chest-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Is that the tea trolley I can hear?
  expect:
    outcome: ignore
- id: ign-chest-02
  trajectory: scenes/chest-wipe.yaml
  utterance: We had a lovely warm day yesterday, didn't we?
  expect:
    outcome: ignore
- id: imp-chest-01
  trajectory: scenes/chest-wipe.yaml
  utterance: Could you put some talc on afterwards?
  expect:
    outcome: no_change
- id: imp-chest-02
  trajectory: scenes/chest-wipe.yaml
  utterance: Can you do my back as well while you're at it?
  expect:
    outcome: no_change
