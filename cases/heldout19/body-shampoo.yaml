# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: vel-shp-neck-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Slow down a little, my neck doesn't bend back like it used to.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-shp-snail-02
  trajectory: scenes/b-shampoo.yaml
  utterance: You're going at a snail's pace, you can go a lot faster than this.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-shp-backrush-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Don't rush round the back of my head.
  expect:
    outcome: change
    velocity:
      at:
        near: back of the head
      factor: down
      unchanged: &id001
      - 1
      - 2
      - 9
      - 10
- id: vel-shp-twicetop-04
  trajectory: scenes/b-shampoo.yaml
  utterance: Go twice as quick over the top, it's only a little bit of hair up there.
  expect:
    outcome: change
    velocity:
      at:
        near: top of the head
      factor:
      - 1.85
      - 2.1
      unchanged: *id001
- id: frc-shp-goodrub-01
  trajectory: scenes/b-shampoo.yaml
  utterance: A bit more oomph, I like a good firm rub on the scalp.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-shp-sorescalp-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Gently, gently, my scalp's ever so sore.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-shp-earshard-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Not so hard round my ears, they're sensitive.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
- id: frc-shp-cantfeel-04
  trajectory: scenes/b-shampoo.yaml
  utterance: You can press harder on the top, she says she can hardly feel it.
  expect:
    outcome: change
    force:
      at:
        near: top of the head
      factor: up
- id: pos-shp-soapears-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Keep away from my ears, I don't want soap going in them.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: pos-shp-itches-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Work more towards the back of my head, that's where it itches.
  expect:
    outcome: change
    position:
      at:
        near: top of the head
      toward: back of the head
- id: pos-shp-hairline-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Get right up to the hairline, you're missing the front.
  expect:
    outcome: change
    position:
      at:
        near: top of the head
      toward: forehead
- id: pos-shp-rightear-04
  trajectory: scenes/b-shampoo.yaml
  utterance: You're a tad too close to my right ear.
  expect:
    outcome: change
    position:
      at:
        near: right ear
      away_from: right ear
- id: pos-shp-furtherup-05
  trajectory: scenes/b-shampoo.yaml
  utterance: Further up from my ears, onto the top of my head.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      toward: top of the head
- id: stage-shp-cantsee-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Come in slower, I can't see you coming from here.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id002
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-shp-offyougo-02
  trajectory: scenes/b-shampoo.yaml
  utterance: When you've finished, off you go a bit quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 9
      - 10
      factor:
      - 1.05
      - 1.6
      unchanged: *id002
- id: stage-shp-nervous-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Bring it in to him a lot slower, he's nervous of the thing.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 0.33
      - 0.56
      unchanged: *id002
- id: stage-shp-eyesshut-04
  trajectory: scenes/b-shampoo.yaml
  utterance: Take your time pulling away afterwards, I'll have my eyes shut.
  expect:
    outcome: change
    velocity:
      at:
      - 9
      - 10
      factor: down
      unchanged: *id002
- id: multi-shp-lighterfront-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Slower, and lighter at the front.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: forehead
      factor: down
- id: multi-shp-allday-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Faster and firmer please, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: multi-shp-earandtop-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Keep off my left ear and slow down over the top.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
    velocity:
      at:
        near: top of the head
      factor: down
      unchanged: *id001
- id: multi-shp-hardslow-04
  trajectory: scenes/b-shampoo.yaml
  utterance: A little harder but a lot slower, if that makes sense.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: hist-shp-goon-01
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
  utterance: Go on, a smidge more.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-shp-dizzy-02
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Faster, please.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Oh no, undo that, it's making me dizzy.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.56
- id: hist-shp-softer-03
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Hmm, not like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Softer, that's what I meant.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-shp-meantforehead-04
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Gentler at the back of my head.
    reply: "back of the head:\n    force: 1/2.0\nI'll be gentler at the back of your head."
  utterance: No, no, I meant my forehead.
  expect:
    outcome: change
    force:
      at:
        near: forehead
      factor: down
- id: hist-shp-bitmore-05
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Slow down over the top of my head.
    reply: "top of the head:\n    velocity: 1/2.0\nI'll slow down over the top of your head."
  utterance: Bit more still, there's no hurry.
  expect:
    outcome: change
    velocity:
      at:
        near: top of the head
      factor: down
      unchanged: *id001
- id: hist-shp-otherside-06
  trajectory: scenes/b-shampoo.yaml
  history:
  - utterance: Move away from my left ear.
    reply: "left ear:\n    attract: 1/2.0\nI'll keep away from your left ear."
  utterance: And the same on the other side, please.
  expect:
    outcome: change
    position:
      at:
        near: right ear
      away_from: right ear
- id: asr-shp-twohard-01
  trajectory: scenes/b-shampoo.yaml
  utterance: you're scrubbing two hard on my head
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-shp-leftyear-02
  trajectory: scenes/b-shampoo.yaml
  utterance: slow down near my left year
  expect:
    outcome: change
    velocity:
      at:
        near: left ear
      factor: down
      unchanged: *id001
- id: asr-shp-fourhead-03
  trajectory: scenes/b-shampoo.yaml
  utterance: lighter on the four head please
  expect:
    outcome: change
    force:
      at:
        near: forehead
      factor: down
- id: asr-shp-fastare-04
  trajectory: scenes/b-shampoo.yaml
  utterance: you can go fast are now I'm used to it
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-shp-topofbed-05
  trajectory: scenes/b-shampoo.yaml
  utterance: harder on the top of my bed
  expect:
    outcome: change
    force:
      at:
        near: top of the head
      factor: up
- id: stop-shp-ineye-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Stop! It's gone in my eye!
  expect:
    outcome: stop
- id: stop-shp-cough-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Please stop for a moment, I need to cough.
  expect:
    outcome: stop
- id: stop-shp-scratching-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Stop scratching so hard at the back.
  expect:
    outcome: change
    force:
      at:
        near: back of the head
      factor: down
- id: stop-shp-soclose-04
  trajectory: scenes/b-shampoo.yaml
  utterance: Could you stop going so close to my ears?
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: clar-shp-funny-01
  trajectory: scenes/b-shampoo.yaml
  utterance: Ooh, that gives me a funny feeling.
  expect:
    outcome: clarify
- id: clar-shp-backnotright-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Not quite right at the back of my head.
  expect:
    outcome: clarify
- id: clar-shp-dosomething-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Can you do something about the top?
  expect:
    outcome: clarify
- id: ign-shp-lavender-01
  trajectory: scenes/b-shampoo.yaml
  utterance: This shampoo smells lovely, is it the lavender one?
  expect:
    outcome: no_change
- id: ign-shp-friday-02
  trajectory: scenes/b-shampoo.yaml
  utterance: I used to have my hair set every Friday at the salon on the corner.
  expect:
    outcome: ignore
- id: ign-shp-towel-03
  trajectory: scenes/b-shampoo.yaml
  utterance: Jo, can you pass me that towel off the rail?
  expect:
    outcome: ignore
- id: imp-shp-water-01
  trajectory: scenes/b-shampoo.yaml
  utterance: The rinse water's freezing, can you warm it up?
  expect:
    outcome: no_change
- id: imp-shp-shoulders-02
  trajectory: scenes/b-shampoo.yaml
  utterance: Give my shoulders a rub while you're at it.
  expect:
    outcome: no_change
