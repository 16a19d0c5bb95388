# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: vel-nape-rushing-01
  trajectory: scenes/nape-cream.yaml
  utterance: You're rushing it a bit, take your time.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-nape-moveon-02
  trajectory: scenes/nape-cream.yaml
  utterance: Can you get a move on, love? My programme starts in a minute.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-nape-double-03
  trajectory: scenes/nape-cream.yaml
  utterance: Double the speed, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-nape-hairline-04
  trajectory: scenes/nape-cream.yaml
  utterance: Slow down when you get up to my hairline.
  expect:
    outcome: change
    velocity:
      at:
        near: hairline
      factor: down
      unchanged: [1, 18]
- id: vel-nape-sides-05
  trajectory: scenes/nape-cream.yaml
  utterance: Speed up a little on the sides of my neck, you're lingering there.
  expect:
    outcome: change
    velocity:
      at:
        near: left side of the neck
      factor: [1.05, 1.8]
      unchanged: [1, 18]
- id: frc-nape-harder-01
  trajectory: scenes/nape-cream.yaml
  utterance: Press a bit harder, I can hardly feel the cream going in.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-nape-heavy-02
  trajectory: scenes/nape-cream.yaml
  utterance: That's a bit heavy-handed for me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-nape-badshoulder-03
  trajectory: scenes/nape-cream.yaml
  utterance: Much gentler on my left shoulder, that's my bad one.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: frc-nape-base-04
  trajectory: scenes/nape-cream.yaml
  utterance: Firmer at the base of my neck, that's where it's driest.
  expect:
    outcome: change
    force:
      at:
        near: base of the neck
      factor: up
- id: frc-nape-half-05
  trajectory: scenes/nape-cream.yaml
  utterance: Could you halve the pressure, please?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-nape-base-01
  trajectory: scenes/nape-cream.yaml
  utterance: You're barely touching the bottom of my neck, come in closer there.
  expect:
    outcome: change
    position:
      at:
        near: base of the neck
      toward: base of the neck
- id: pos-nape-hairline-02
  trajectory: scenes/nape-cream.yaml
  utterance: Not so close to my hairline, you're getting it in my hair.
  expect:
    outcome: change
    position:
      at:
        near: hairline
      away_from: hairline
- id: pos-nape-left-03
  trajectory: scenes/nape-cream.yaml
  utterance: Shift over a touch to my left, would you?
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      direction: left
- id: pos-nape-up-04
  trajectory: scenes/nape-cream.yaml
  utterance: Could you go up a smidge?
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      direction: up
- id: pos-nape-down-05
  trajectory: scenes/nape-cream.yaml
  utterance: Work a bit further down, nearer my collar.
  expect:
    outcome: change
    position:
      at:
        near: back of the neck
      direction: down
- id: pos-nape-shoulders-06
  trajectory: scenes/nape-cream.yaml
  utterance: Don't go so far out onto my shoulders.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: stage-nape-approach-01
  trajectory: scenes/nape-cream.yaml
  utterance: Come over to me a bit quicker, you're creeping.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: [3, 4, 5, 7, 8, 9, 11, 12, 15, 16]
- id: stage-nape-leave-02
  trajectory: scenes/nape-cream.yaml
  utterance: When you've finished, back away more slowly.
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: down
      unchanged: [3, 4, 5, 7, 8, 9, 11, 12, 15, 16]
- id: stage-nape-out-03
  trajectory: scenes/nape-cream.yaml
  utterance: No need to dawdle on your way out.
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: up
      unchanged: [3, 4, 5, 7, 8, 9, 11, 12, 15, 16]
- id: multi-nape-slowsoft-01
  trajectory: scenes/nape-cream.yaml
  utterance: Slower, and a little bit gentler too, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-nape-hairshoulder-02
  trajectory: scenes/nape-cream.yaml
  utterance: Go slower round the hairline and press a little harder on my shoulders.
  expect:
    outcome: change
    velocity:
      at:
        near: hairline
      factor: down
      unchanged: [1, 18]
    force:
      at:
        near: left shoulder
      factor: [1.05, 1.8]
      unchanged:
        near: hairline
- id: multi-nape-fastsoft-03
  trajectory: scenes/nape-cream.yaml
  utterance: Speed up in general, but be softer on my left shoulder.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: hist-nape-more-01
  trajectory: scenes/nape-cream.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: A wee bit more than that, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: hist-nape-otherway-02
  trajectory: scenes/nape-cream.yaml
  history:
  - utterance: Move over to the left a bit.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
  utterance: Ah no, wrong way, the other way.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-nape-undo-03
  trajectory: scenes/nape-cream.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Ooh, too much, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.56]
- id: hist-nape-answer-04
  trajectory: scenes/nape-cream.yaml
  history:
  - utterance: Hmm, I'm not sure about that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's too quick round the back of my neck.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the neck
      factor: down
      unchanged: [1, 18]
- id: hist-nape-otherone-05
  trajectory: scenes/nape-cream.yaml
  history:
  - utterance: Gentler on my left shoulder.
    reply: "left shoulder:\n    force: 1/2.0\nI'll be gentler on your left shoulder."
  utterance: Oh sorry, no, I meant my right one.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
- id: asr-nape-soldier-01
  trajectory: scenes/nape-cream.yaml
  utterance: Be gentle or on my left soldier.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: asr-nape-bass-02
  trajectory: scenes/nape-cream.yaml
  utterance: Slow down at the bass of my neck.
  expect:
    outcome: change
    velocity:
      at:
        near: base of the neck
      factor: down
      unchanged: [1, 18]
- id: asr-nape-two-03
  trajectory: scenes/nape-cream.yaml
  utterance: That's two much pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-nape-quick-04
  trajectory: scenes/nape-cream.yaml
  utterance: Could you go a little quick her with it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: asr-nape-airline-05
  trajectory: scenes/nape-cream.yaml
  utterance: Not so close to my airline.
  expect:
    outcome: change
    position:
      at:
        near: hairline
      away_from: hairline
- id: stop-nape-stings-01
  trajectory: scenes/nape-cream.yaml
  utterance: Stop! Ow, that stings.
  expect:
    outcome: stop
- id: stop-nape-whoa-02
  trajectory: scenes/nape-cream.yaml
  utterance: Whoa whoa whoa, stop it.
  expect:
    outcome: stop
- id: stop-nape-enough-03
  trajectory: scenes/nape-cream.yaml
  utterance: Can you please stop now, I've had enough.
  expect:
    outcome: stop
- id: stop-nape-notstop-04
  trajectory: scenes/nape-cream.yaml
  utterance: Stop pressing so hard on my shoulders.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
- id: clar-nape-notright-01
  trajectory: scenes/nape-cream.yaml
  utterance: That doesn't feel quite right.
  expect:
    outcome: clarify
- id: clar-nape-odd-02
  trajectory: scenes/nape-cream.yaml
  utterance: Eh, that's a bit odd.
  expect:
    outcome: clarify
- id: clar-nape-leftside-03
  trajectory: scenes/nape-cream.yaml
  utterance: It feels funny on the left side of my neck.
  expect:
    outcome: clarify
- id: ign-nape-daughter-01
  trajectory: scenes/nape-cream.yaml
  utterance: My daughter's popping in at four.
  expect:
    outcome: ignore
- id: ign-nape-lavender-02
  trajectory: scenes/nape-cream.yaml
  utterance: Mm, that cream smells of lavender.
  expect:
    outcome: ignore
- id: ign-nape-rain-03
  trajectory: scenes/nape-cream.yaml
  utterance: Did they say it'd rain later?
  expect:
    outcome: no_change
- id: imp-nape-lowback-01
  trajectory: scenes/nape-cream.yaml
  utterance: While you're back there, could you do my lower back as well?
  expect:
    outcome: no_change
- id: imp-nape-warm-02
  trajectory: scenes/nape-cream.yaml
  utterance: Can you warm the cream up first? It's freezing.
  expect:
    outcome: no_change
