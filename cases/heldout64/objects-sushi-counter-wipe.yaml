# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
- id: obj-sus-vel-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Could you go a wee bit quicker? I've got the lunch crowd in at twelve.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-sus-vel-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: You're taking an age over this, speed it up.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-sus-vel-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: That's far too fast for a counter full of crockery, slow right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-sus-vel-04
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Take it slower when you go round the teacups, they're the good ones.
  expect:
    outcome: change
    velocity:
      at: {near: tea cups}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 17, 18, 19, 20]
- id: obj-sus-frc-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: There's dried rice stuck on, put a bit more elbow grease into it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-sus-frc-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Ease off the pressure, it's lacquered wood, not a chopping board.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-sus-frc-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Scrub harder by the soy sauce, there's a sticky ring there.
  expect:
    outcome: change
    force:
      at: {near: soy sauce bottle}
      factor: up
      unchanged: &id002 [6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19, 20]
- id: obj-sus-pos-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Get in closer to the ginger pot, you're missing the bit right next to it.
  expect:
    outcome: change
    position:
      at: {near: pickled ginger pot}
      toward: pickled ginger pot
- id: obj-sus-pos-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Give the menu stand a wider berth, it tips over if you look at it.
  expect:
    outcome: change
    position:
      at: {near: menu stand}
      away_from: menu stand
- id: obj-sus-pos-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Not so close to the chopsticks, please.
  expect:
    outcome: change
    position:
      at: {near: chopsticks}
      away_from: chopsticks
- id: obj-sus-pos-04
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Could you scoot the whole thing over to the left a touch?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-sus-pos-05
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Reach a little further forward, you're not getting right to the far edge.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-sus-pos-06
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Bring the whole lot back a few centimetres towards my side.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-sus-stage-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: On your way back to the rest position, slow down, you swing that arm about.
  expect:
    outcome: change
    velocity:
      at: [21]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
- id: obj-sus-stage-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Can you come in more slowly at the beginning, before you start wiping?
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-sus-multi-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Slower and a lot gentler, please, this counter's brand new.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.33, 0.6]
- id: obj-sus-multi-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Stay clear of the soy sauce bottle, and you can speed up generally.
  expect:
    outcome: change
    position:
      at: {near: soy sauce bottle}
      away_from: soy sauce bottle
    velocity: {at: all, factor: up}
- id: obj-sus-multi-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Press lighter round the ginger pot but get a move on with the rest of it.
  expect:
    outcome: change
    force:
      at: {near: pickled ginger pot}
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 11, 12, 13, 14, 15, 16, 17, 18, 19]
    velocity:
      at: *id001
      factor: up
- id: obj-sus-hist-01
  trajectory: scenes/sushi-counter-wipe.yaml
  history:
  - {utterance: Slow down a little., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Mm, a bit more than that, love.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-sus-hist-02
  trajectory: scenes/sushi-counter-wipe.yaml
  history:
  - {utterance: Press harder near the bamboo mat., reply: "bamboo mat:\n    force: 2.0\nI'm pressing harder\
      \ near the bamboo mat."}
  utterance: Sorry, not the mat, I meant by the chopsticks.
  expect:
    outcome: change
    force:
      at: {near: chopsticks}
      factor: up
- id: obj-sus-hist-03
  trajectory: scenes/sushi-counter-wipe.yaml
  history:
  - {utterance: Keep away from the tea cups., reply: "tea cups:\n    attract: 1/2.0\nI'm keeping away\
      \ from the tea cups."}
  utterance: Actually that's leaving a dirty patch, put it back how it was.
  expect:
    outcome: change
    position:
      at: {closest: tea cups, count: 1}
      toward: tea cups
- id: obj-sus-hist-04
  trajectory: scenes/sushi-counter-wipe.yaml
  history:
  - {utterance: Something's off near the menu., reply: "global:\n    clarification: true\nWhat would you\
      \ like me to change near the menu stand?"}
  utterance: You're whizzing past it.
  expect:
    outcome: change
    velocity:
      at: {near: menu stand}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-sus-asr-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: go slow or near the soil sauce bottle
  expect:
    outcome: change
    velocity:
      at: {near: soy sauce bottle}
      factor: down
      unchanged: *id002
- id: obj-sus-asr-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: press hard her on the bam boo mat
  expect:
    outcome: change
    force:
      at: {near: bamboo mat}
      factor: up
      unchanged: [3, 4, 7, 8, 9, 14, 15, 20]
- id: obj-sus-asr-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: keep a way from the pickle ginger pot
  expect:
    outcome: change
    position:
      at: {near: pickled ginger pot}
      away_from: pickled ginger pot
- id: obj-sus-asr-04
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: shift a bit to the rite please
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-sus-stop-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Stop! Somebody's left their phone on the counter.
  expect: &id003 {outcome: stop}
- id: obj-sus-stop-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Okay, please stop now, that's plenty for today.
  expect: *id003
- id: obj-sus-stop-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Stop dragging the cloth so hard across the bamboo mat.
  expect:
    outcome: change
    force:
      at: {near: bamboo mat}
      factor: down
- id: obj-sus-clar-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: No, that's not how I like it done.
  expect: &id004 {outcome: clarify}
- id: obj-sus-clar-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: That doesn't look right around the tea cups.
  expect: *id004
- id: obj-sus-clar-03
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Ugh, can you do it some other way?
  expect: *id004
- id: obj-sus-ign-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: The salmon's come in fresh this morning, lovely colour on it.
  expect: {outcome: ignore}
- id: obj-sus-ign-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Kenji, can you grab more nori from the back?
  expect: &id005 {outcome: no_change}
- id: obj-sus-imp-01
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Mind the sake bottle, go slower near it.
  expect: *id005
- id: obj-sus-imp-02
  trajectory: scenes/sushi-counter-wipe.yaml
  utterance: Give the rice cooker some room, it's still hot.
  expect: *id005
