# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: vel-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Could you not rush it, love? Take your time.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Bit quicker, I've got the physio coming at ten.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: You're going like a snail, pick it up a lot.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Could you do it at half the speed you're going?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: vel-slv-05
  trajectory: scenes/sleeve-roll.yaml
  utterance: Slow down when you're going over my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: right elbow
      factor: down
      unchanged:
      - 3
- id: frc-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: That's pinching a bit, can you loosen your grip?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: You can press firmer, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Ooh, far too heavy-handed round the wrist.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
      - 7
- id: frc-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Roughly half that grip would do me.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: frc-slv-05
  trajectory: scenes/sleeve-roll.yaml
  utterance: A tad more pressure by my elbow so the fold holds.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: up
      unchanged:
      - 3
- id: pos-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Keep a little closer to my wrist.
  expect:
    outcome: change
    position:
      at:
        near: right wrist
      toward: right wrist
- id: pos-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Don't come so near my elbow, it's sore.
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      away_from: right elbow
- id: pos-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: When you're at my wrist, work your way a bit further up.
  expect:
    outcome: change
    position:
      at:
        near: right wrist
      toward: right elbow
- id: pos-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Shift it over to the left a touch.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-slv-05
  trajectory: scenes/sleeve-roll.yaml
  utterance: Bring it back down my arm a bit at the elbow.
  expect:
    outcome: change
    position:
      at:
        near: right elbow
      toward: right wrist
- id: stage-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Slow down on the way in, you made me jump.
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
      - 5
      - 6
      - 7
- id: stage-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: You can zip off faster once you've let go.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
- id: stage-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Come at me a bit slower to start with, when you're reaching over.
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
      - 5
      - 6
      - 7
- id: stage-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Hurry up on the way back, that bit's boring.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
- id: multi-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Slower, and ease off at my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
      - 3
- id: multi-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Go a bit faster and press a little harder overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Lighter on my wrist but stay in closer to it.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
      - 7
    position:
      at:
        near: right wrist
      toward: right wrist
- id: multi-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Move a touch to the right and slow the whole thing down.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    velocity:
      at: all
      factor: down
- id: hist-slv-01
  trajectory: scenes/sleeve-roll.yaml
  history:
  - utterance: Slow down a little.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slightly more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-slv-02
  trajectory: scenes/sleeve-roll.yaml
  history:
  - utterance: Press harder at my elbow.
    reply: "right elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: Hmm, actually undo that.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
      unchanged:
      - 3
- id: hist-slv-03
  trajectory: scenes/sleeve-roll.yaml
  history:
  - utterance: Something feels off.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's dragging, you're going too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-slv-04
  trajectory: scenes/sleeve-roll.yaml
  history:
  - utterance: Go easier on my wrist.
    reply: "right wrist:\n    force: 1/2.0\nI'm being gentler at your wrist."
  utterance: No, no, I meant round the elbow, not the wrist.
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: down
- id: asr-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: slow or please your going to quick
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: be more jen tell on my risk please it's bony
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
      - 7
- id: asr-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: could you go a bit quick her than that
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: press a bit hard around the el bow
  expect:
    outcome: change
    force:
      at:
        near: right elbow
      factor: up
      unchanged:
      - 3
- id: asr-slv-05
  trajectory: scenes/sleeve-roll.yaml
  utterance: moved to the left a tiny bit
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: stop-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Stop! You've caught my skin.
  expect:
    outcome: stop
- id: stop-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Okay please stop now, my shoulder's cramping.
  expect:
    outcome: stop
- id: stop-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Hang on, stop a sec, my watch strap is in the way.
  expect:
    outcome: stop
- id: stop-slv-04
  trajectory: scenes/sleeve-roll.yaml
  utterance: Stop squeezing my wrist so much.
  expect:
    outcome: change
    force:
      at:
        near: right wrist
      factor: down
      unchanged:
      - 7
- id: clar-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Hmm, no, that's not how my carer does it.
  expect:
    outcome: clarify
- id: clar-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Something feels funny near my elbow.
  expect:
    outcome: clarify
- id: clar-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Ugh. I don't know about this.
  expect:
    outcome: clarify
- id: ign-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: This shirt was my husband's favourite, you know.
  expect:
    outcome: ignore
- id: ign-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Did you see the cricket score last night?
  expect:
    outcome: no_change
- id: ign-slv-03
  trajectory: scenes/sleeve-roll.yaml
  utterance: Oh sorry, that was me chatting to the nurse.
  expect:
    outcome: ignore
- id: imp-slv-01
  trajectory: scenes/sleeve-roll.yaml
  utterance: Could you give the shirt a quick iron while you're there?
  expect:
    outcome: no_change
- id: imp-slv-02
  trajectory: scenes/sleeve-roll.yaml
  utterance: Pop my hearing aid in after, will you?
  expect:
    outcome: no_change
