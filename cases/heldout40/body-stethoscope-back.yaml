# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: vel-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Could you get a move on? I'm freezing with my top off.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Slow down a little, you're making me jumpy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Take your time on the lower two, I need to breathe out properly.
  expect:
    outcome: change
    velocity:
      at: {near: left lower back}
      factor: down
      unchanged: {near: left shoulder blade}
- id: vel-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: Twice the speed would be grand, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-steth-05
  trajectory: scenes/stethoscope-back.yaml
  utterance: Crikey, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: frc-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: You're pushing that thing into me quite hard.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Press it on a little firmer, the doctor said it needs good contact.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Go easy on my right shoulder blade, it's tender from the fall.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: left shoulder blade}
- id: frc-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: Honestly, about half the pressure you've got on now would do.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-steth-05
  trajectory: scenes/stethoscope-back.yaml
  utterance: You'll need to lean on a lot harder for the bottom ones, it keeps slipping.
  expect:
    outcome: change
    force:
      at: {near: right lower back}
      factor: [1.8, 3.0]
      unchanged: {near: right shoulder blade}
- id: pos-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Can you shift it a smidge to the left?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: pos-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: You're a tad high, drop it down a couple of centimetres.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: pos-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: For the top two, come in a bit nearer my neck.
  expect:
    outcome: change
    position:
      at: {near: left shoulder blade}
      toward: neck
- id: pos-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: Keep off my right shoulder blade, I've got a bruise there.
  expect:
    outcome: change
    position:
      at: {near: right shoulder blade}
      away_from: right shoulder blade
- id: pos-steth-05
  trajectory: scenes/stethoscope-back.yaml
  utterance: On the bottom ones, go a touch further up my back.
  expect:
    outcome: change
    position:
      at: {near: left lower back}
      direction: up
- id: pos-steth-06
  trajectory: scenes/stethoscope-back.yaml
  utterance: A wee bit more to the right when you do the low ones.
  expect:
    outcome: change
    position:
      at: {near: right lower back}
      direction: right
- id: stage-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Much slower coming in to my back please, it makes me flinch.
  expect:
    outcome: change
    velocity:
      at: &id002 [1, 2]
      factor: [0.33, 0.56]
      unchanged: &id001 [3, 4, 6, 7, 9, 10, 12, 13]
- id: stage-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Once you're done listening, you can whip away quicker.
  expect:
    outcome: change
    velocity:
      at: &id003 [14, 15]
      factor: up
      unchanged: *id001
- id: stage-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Come over a bit quicker to start with, it's only the listening bit that wants to be slow.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: [1.05, 1.6]
      unchanged: *id001
- id: multi-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Slower, and a bit gentler too if you can.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Press harder on the bottom ones but hurry up with the top ones.
  expect:
    outcome: change
    force:
      at: {near: left lower back}
      factor: up
      unchanged: {near: left shoulder blade}
    velocity:
      at: {near: right shoulder blade}
      factor: up
      unchanged: {near: right lower back}
- id: multi-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Speed up a bit and shift the whole thing an inch to the right.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position: {at: all, direction: right}
- id: multi-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: Softer on my left side, and come in slower to begin with.
  expect:
    outcome: change
    force:
      at: {near: left shoulder blade}
      factor: down
      unchanged: {near: right shoulder blade}
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: hist-steth-01
  trajectory: scenes/stethoscope-back.yaml
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a bit faster."}
  utterance: Ooh, that's better, a touch more of that if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-steth-02
  trajectory: scenes/stethoscope-back.yaml
  history:
  - {utterance: Press harder on my left lower back., reply: "left lower back:\n    force: 2.0\nI'm pressing\
      \ harder on your left lower back."}
  utterance: No, sorry, I meant the right-hand side.
  expect:
    outcome: change
    force:
      at: {near: right lower back}
      factor: up
      unchanged: {near: left shoulder blade}
- id: hist-steth-03
  trajectory: scenes/stethoscope-back.yaml
  history:
  - {utterance: Shift it up a bit., reply: "global:\n    shift:\n        up: 0.02\nI'm moving a little\
      \ higher."}
  utterance: Oops, no, I meant the opposite direction to that.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: hist-steth-04
  trajectory: scenes/stethoscope-back.yaml
  history:
  - {utterance: That doesn't feel right., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change?"}
  utterance: It's cold and it's digging in, just lay it on more lightly.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-steth-05
  trajectory: scenes/stethoscope-back.yaml
  history:
  - {utterance: 'Much slower, please.', reply: "global:\n    velocity: 1/2.5\nI'm slowing right down."}
  utterance: Actually, put the speed back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.3, 2.7]
- id: asr-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: go a bit slow her would you
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: press light her on my left shoulder played
  expect:
    outcome: change
    force:
      at: {near: left shoulder blade}
      factor: down
      unchanged: {near: right shoulder blade}
- id: asr-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: can you nudge it up high her
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: asr-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: be quick her pulling away at the end
  expect:
    outcome: change
    velocity:
      at: *id003
      factor: up
      unchanged: *id001
- id: stop-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Stop, stop, that's freezing!
  expect: {outcome: stop}
- id: stop-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Oh, please stop a sec, I need to cough.
  expect: {outcome: stop}
- id: stop-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Can you stop now, love? I feel a bit faint.
  expect: {outcome: stop}
- id: stop-steth-04
  trajectory: scenes/stethoscope-back.yaml
  utterance: Stop digging that thing into me so hard.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Hmm, no, that isn't quite right somehow.
  expect: {outcome: clarify}
- id: clar-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Something about that feels off on my left side.
  expect: {outcome: clarify}
- id: clar-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: Ooh, I'm not keen on how that feels on my back.
  expect: {outcome: clarify}
- id: ign-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: My daughter's picking me up at three.
  expect: {outcome: ignore}
- id: ign-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Is the doctor looking at these results today?
  expect: {outcome: no_change}
- id: ign-steth-03
  trajectory: scenes/stethoscope-back.yaml
  utterance: I was a nurse myself for thirty years, you know.
  expect: {outcome: ignore}
- id: imp-steth-01
  trajectory: scenes/stethoscope-back.yaml
  utterance: Warm that thing up first, it's like ice.
  expect: {outcome: no_change}
- id: imp-steth-02
  trajectory: scenes/stethoscope-back.yaml
  utterance: Have a listen to my tummy instead, would you?
  expect: {outcome: no_change}
