# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
- id: obj-toy-vel-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Come on, chop chop, I'd like this shelf done before teatime.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-toy-vel-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Ooh, slow right down by the snow globe, it's glass.
  expect:
    outcome: change
    velocity:
      at:
        near: snow globe
      factor: down
      unchanged:
        near: teddy bear
- id: obj-toy-vel-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Take it maybe twenty percent slower, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.76
      - 0.84
- id: obj-toy-vel-04
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Just a tad quicker, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-toy-frc-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: You're barely touching the dust, press on a bit more.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-toy-frc-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Be really gentle going past the piggy bank, it's got a crack in it.
  expect:
    outcome: change
    force:
      at:
        near: piggy bank
      factor: down
      unchanged:
        near: teddy bear
- id: obj-toy-frc-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Ease off the pressure a lot, you'll knock everything over.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-toy-pos-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Get in closer round the teddy, there's fluff all round him.
  expect:
    outcome: change
    position:
      at:
        near: teddy bear
      toward: teddy bear
- id: obj-toy-pos-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Don't go so near the night light, it's plugged in.
  expect:
    outcome: change
    position:
      at:
        near: night light
      away_from: night light
- id: obj-toy-pos-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Shift over to the left a couple of centimetres.
  expect:
    outcome: change
    position:
      at: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      direction: left
- id: obj-toy-pos-04
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Lift the duster up a touch, you're catching the lip of the shelf.
  expect:
    outcome: change
    position:
      at: *id001
      direction: up
- id: obj-toy-pos-05
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Can you work a little more over to the right?
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-toy-pos-06
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Go a bit further away from me, nearer the wall.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-toy-stage-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: When you're done and heading back, you can go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 15
      factor: up
      unchanged: &id002
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
- id: obj-toy-stage-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Come in slower when you're on your way over to the shelf.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: *id002
- id: obj-toy-multi-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Slower and a bit softer, please, it's all quite delicate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-toy-multi-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Speed up generally, but go easy on the pressure near the globe.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: snow globe
      factor: down
      unchanged:
        near: teddy bear
- id: obj-toy-multi-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Mind the toy train, give it more room, and slow down a little while you're at it.
  expect:
    outcome: change
    position:
      at:
        near: toy train
      away_from: toy train
    velocity:
      at: all
      factor: down
- id: obj-toy-hist-01
  trajectory: scenes/toy-shelf-dusting.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Hmm, still a bit quick for me, do that again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-toy-hist-02
  trajectory: scenes/toy-shelf-dusting.yaml
  history:
  - utterance: Press harder near the picture books, they're really dusty.
    reply: "picture books:\n    force: 2.0\nI'm pressing harder around the picture books."
  utterance: Actually, forget that, the books were fine as they were.
  expect:
    outcome: change
    force:
      at:
        near: picture books
      factor: down
      unchanged:
        near: teddy bear
- id: obj-toy-hist-03
  trajectory: scenes/toy-shelf-dusting.yaml
  history:
  - utterance: Move closer to the piggy bank.
    reply: "piggy bank:\n    attract: 2.0\nI'm moving closer to the piggy bank."
  utterance: Other way, other way!
  expect:
    outcome: change
    position:
      at:
        near: piggy bank
      away_from: piggy bank
- id: obj-toy-hist-04
  trajectory: scenes/toy-shelf-dusting.yaml
  history:
  - utterance: Something's not right around the toy train.
    reply: "global:\n    clarification: true\nWhat would you like me to change around the toy train?"
  utterance: You're going too fast there, it's wobbling.
  expect:
    outcome: change
    velocity:
      at:
        near: toy train
      factor: down
      unchanged:
        near: night light
- id: obj-toy-asr-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: go slow were near the teddy bare
  expect:
    outcome: change
    velocity:
      at:
        near: teddy bear
      factor: down
      unchanged:
        near: snow globe
- id: obj-toy-asr-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: press hard are on the picture box
  expect:
    outcome: change
    force:
      at:
        near: picture books
      factor: up
      unchanged:
        near: teddy bear
- id: obj-toy-asr-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: be jen tler round the piggy bang
  expect:
    outcome: change
    force:
      at:
        near: piggy bank
      factor: down
      unchanged:
        near: night light
- id: obj-toy-asr-04
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: keep a way from the snow glow please
  expect:
    outcome: change
    position:
      at:
        near: snow globe
      away_from: snow globe
- id: obj-toy-stop-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Stop! Stop, the train's about to fall off.
  expect:
    outcome: stop
- id: obj-toy-stop-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Okay, that's plenty of dusting, please stop.
  expect:
    outcome: stop
- id: obj-toy-stop-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Can you stop scrubbing so hard at the picture books?
  expect:
    outcome: change
    force:
      at:
        near: picture books
      factor: down
      unchanged:
        near: teddy bear
- id: obj-toy-clar-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Hmm. No. That's not what I had in mind.
  expect:
    outcome: clarify
- id: obj-toy-clar-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: I'm not happy with how you're doing the snow globe.
  expect:
    outcome: clarify
- id: obj-toy-clar-03
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Ooh, I'm not sure I like the look of that.
  expect:
    outcome: clarify
- id: obj-toy-ign-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: That teddy bear was mine when I was a little girl, you know.
  expect:
    outcome: ignore
- id: obj-toy-ign-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Did anyone feed the cat this morning?
  expect:
    outcome: ignore
- id: obj-toy-imp-01
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Careful of the goldfish bowl on the end there.
  expect:
    outcome: no_change
- id: obj-toy-imp-02
  trajectory: scenes/toy-shelf-dusting.yaml
  utterance: Slow down near the model aeroplane, the wings come off.
  expect:
    outcome: no_change
