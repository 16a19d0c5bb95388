# cases/heldout36: held-back set, never tune on it (see README.md)
cases:
- id: vel-toes-frantic-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Ease up on the speed, it's all a bit frantic.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-toes-twiceasfast-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Honestly you could go twice as fast and I'd be fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 2.2
- id: vel-toes-leftstiff-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Go a little slower on my left toes, they're the stiff ones.
  expect:
    outcome: change
    velocity:
      at:
        near: left toes
      factor:
      - 0.6
      - 0.97
      unchanged:
        near: right toes
- id: vel-toes-halfagain-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Speed up by about half again, that's too leisurely.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.4
      - 1.6
- id: vel-toes-rightdown-05
  trajectory: scenes/toe-mobilise.yaml
  utterance: Slow right down, you're rushing me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.6
- id: frc-toes-bittoofirm-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: That's a bit too firm on my toes.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.55
      - 0.95
- id: frc-toes-goodrub-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: You can give the right toes a good firm rub, they can take it.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: up
      unchanged:
        near: left toes
- id: frc-toes-corn-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Much softer, please, I've got a corn there.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-toes-leanon-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Lean on a bit more, I hardly feel a thing.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-toes-third-05
  trajectory: scenes/toe-mobilise.yaml
  utterance: Knock the pressure on my toes down by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.72
- id: pos-toes-uprightfoot-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Can you move further up my right foot? The tight bit's higher up.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      toward: right foot
- id: pos-toes-tenderleft-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Not so close to my left foot, the top of it's tender.
  expect:
    outcome: change
    position:
      at:
        near: left toes
      away_from: left foot
- id: pos-toes-closerright-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Come in closer to my right toes, you're sort of off to the side.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      toward: right toes
- id: pos-toes-nearerleft-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Could you come a bit nearer my left foot? You're only doing the very ends.
  expect:
    outcome: change
    position:
      at:
        near: left toes
      toward: left foot
- id: pos-toes-ankles-05
  trajectory: scenes/toe-mobilise.yaml
  utterance: Can you work further up, towards my ankles?
  expect:
    outcome: change
    position:
      at:
        near: left toes
      toward: left ankle
- id: pos-toes-notrighttoes-06
  trajectory: scenes/toe-mobilise.yaml
  utterance: Not so close to my right toes, please.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      away_from: right toes
- id: stage-toes-pullaway-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Once you've finished and you're pulling away, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 16
      - 17
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 10
      - 11
      - 12
      - 13
      - 14
- id: stage-toes-firstcome-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Bring the thing in more slowly when you first come at my feet.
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
      - 10
      - 11
      - 12
      - 13
      - 14
- id: stage-toes-crossover-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Be slower as you go from the left foot over to the right.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 10
      - 11
      - 12
      - 13
      - 14
- id: multi-toes-softleftslow-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Softer on my left toes and slow it all down a bit.
  expect:
    outcome: change
    force:
      at:
        near: left toes
      factor: down
      unchanged:
        near: right toes
    velocity:
      at: all
      factor:
      - 0.55
      - 0.95
- id: multi-toes-sleep-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Firmer and faster, this is putting me to sleep.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    velocity:
      at: all
      factor: up
- id: multi-toes-footease-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Move up closer to my right foot and ease off the pressure a touch.
  expect:
    outcome: change
    position:
      at:
        near: right toes
      toward: right foot
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-toes-doublehalve-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Double the speed but halve the pressure.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 2.2
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-toes-touchmore-01
  trajectory: scenes/toe-mobilise.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Mm, a touch more than that on the toes.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-toes-forgetthat-02
  trajectory: scenes/toe-mobilise.yaml
  history:
  - utterance: Faster on the way out.
    reply: "waypoint 15:\n    velocity: 2.0\nwaypoint 16:\n    velocity: 2.0\nwaypoint 17:\n    velocity: 2.0\nI'm going faster on the way out."
  utterance: Actually, forget that, go back to how it was.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      - 16
      - 17
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 10
      - 11
      - 12
      - 13
      - 14
- id: hist-toes-evengentler-03
  trajectory: scenes/toe-mobilise.yaml
  history:
  - utterance: Gentler on my left toes.
    reply: "left toes:\n    force: 1/2.0\nI'm being gentler on your left toes."
  utterance: Even gentler than that, if you can.
  expect:
    outcome: change
    force:
      at:
        near: left toes
      factor: down
      unchanged:
        near: right toes
- id: hist-toes-thatfoot-04
  trajectory: scenes/toe-mobilise.yaml
  history:
  - utterance: Something's not right with my right foot.
    reply: "global:\n    clarification: true\nWhat would you like me to change about your right foot?"
  utterance: You're pushing too hard on the toes of that foot.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: down
      unchanged:
        near: left toes
- id: hist-toes-otherway-05
  trajectory: scenes/toe-mobilise.yaml
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Oh no, that's far too slow now, the other way.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-toes-tows-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Be a bit gentler on my tows.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.55
      - 0.95
- id: asr-toes-father-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Go father up my left foot.
  expect:
    outcome: change
    position:
      at:
        near: left toes
      toward: left foot
- id: asr-toes-quickher-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Can you go quick her across my toes please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-toes-write-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Less pressure on the write toes.
  expect:
    outcome: change
    force:
      at:
        near: right toes
      factor: down
      unchanged:
        near: left toes
- id: stop-toes-nail-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Stop! You've caught my nail.
  expect:
    outcome: stop
- id: stop-toes-enough-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Right, my toes have had enough now, stop please.
  expect:
    outcome: stop
- id: stop-toes-cramp-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Oh, just stop for a sec, I've got cramp.
  expect:
    outcome: stop
- id: stop-toes-notstop-04
  trajectory: scenes/toe-mobilise.yaml
  utterance: Stop going so fast, you'll have my toes off.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-toes-dontlike-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Ooh, I don't like that on my toes.
  expect:
    outcome: clarify
- id: clar-toes-leftoff-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Something's a bit off with my left toes.
  expect:
    outcome: clarify
- id: clar-toes-physio-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: Nah, that's not how my physio does it.
  expect:
    outcome: clarify
- id: ign-toes-dance-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: These feet did the foxtrot every Saturday at the Palais, you know.
  expect:
    outcome: ignore
- id: ign-toes-football-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Did you catch the snooker on telly last night?
  expect:
    outcome: no_change
- id: ign-toes-chiropodist-03
  trajectory: scenes/toe-mobilise.yaml
  utterance: I must ring the chiropodist about my appointment.
  expect:
    outcome: ignore
- id: imp-toes-heels-01
  trajectory: scenes/toe-mobilise.yaml
  utterance: Can you do my heels too while you're down there?
  expect:
    outcome: no_change
- id: imp-toes-nailvarnish-02
  trajectory: scenes/toe-mobilise.yaml
  utterance: Paint my toenails red after, would you?
  expect:
    outcome: no_change
