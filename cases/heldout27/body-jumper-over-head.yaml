# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: vel-jmp-ears-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Slower over my head, it keeps catching on my ears.
  expect:
    outcome: change
    velocity:
      at:
        near: head
      factor: down
      unchanged:
        near: chest
- id: vel-jmp-cold-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Could you be a bit quicker? My arms are getting cold.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-jmp-twice-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Do it twice as fast as that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-jmp-tangled-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: Much, much slower please, I'm all tangled up in it.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-jmp-waist-05
  trajectory: scenes/jumper-over-head.yaml
  utterance: Speed up once you get down to my waist.
  expect:
    outcome: change
    velocity:
      at:
        near: waist
      factor: up
      unchanged:
        near: chest
- id: frc-jmp-tugging-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: You're tugging it down too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-jmp-rucked-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Smooth it a little firmer over my chest, it's all rucked up.
  expect:
    outcome: change
    force:
      at:
        near: chest
      factor: up
      unchanged:
        near: waist
- id: frc-jmp-badone-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Not so heavy on my right shoulder, that's my bad one.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: left shoulder
- id: frc-jmp-third-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: Pull it down with about a third less force.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.72
- id: frc-jmp-overhead-05
  trajectory: scenes/jumper-over-head.yaml
  utterance: Be a lot gentler going over my head, I've got a sore scalp.
  expect:
    outcome: change
    force:
      at:
        near: head
      factor:
      - 0.33
      - 0.6
      unchanged:
        near: chest
- id: pos-jmp-glasses-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Keep it further away from my head, you nearly had my glasses off.
  expect:
    outcome: change
    position:
      at:
        near: head
      away_from: head
- id: pos-jmp-bunching-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Closer in to my chest, it's bunching up there.
  expect:
    outcome: change
    position:
      at:
        near: chest
      toward: chest
- id: pos-jmp-lshoulder-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Don't come quite so near my left shoulder.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: pos-jmp-rolled-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: Bring it right down to my waist, it's still rolled up at the bottom.
  expect:
    outcome: change
    position:
      at:
        near: waist
      toward: waist
- id: pos-jmp-hug-05
  trajectory: scenes/jumper-over-head.yaml
  utterance: Hug in a bit closer round my right shoulder.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      toward: right shoulder
- id: stage-jmp-begin-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Come at me a bit slower to begin with.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 6
      - 7
      - 8
      - 10
- id: stage-jmp-finished-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Once you've finished, you can pull back faster.
  expect:
    outcome: change
    velocity:
      at:
      - 11
      - 12
      factor: up
      unchanged: *id001
- id: stage-jmp-bringing-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: As you're bringing it toward me, could you slow it right down.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-jmp-steady-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: When you go off afterwards, take it steady, will you.
  expect:
    outcome: change
    velocity:
      at:
      - 11
      - 12
      factor: down
      unchanged: *id001
- id: multi-jmp-gentlequick-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Gentler, and a bit quicker too.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-jmp-headchest-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Slow down over my head but pull firmer across my chest.
  expect:
    outcome: change
    velocity:
      at:
        near: head
      factor: down
      unchanged:
        near: chest
    force:
      at:
        near: chest
      factor: up
      unchanged:
        near: waist
- id: multi-jmp-halfhalf-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Half the speed and half the pressure, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: multi-jmp-awayslow-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: Stay away from my left shoulder and go a little slower overall.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-jmp-littlemore-01
  trajectory: scenes/jumper-over-head.yaml
  history:
  - utterance: Go slower over my head.
    reply: "head:\n    velocity: 1/2.0\nI'm slowing down over your head."
  utterance: A little bit more than that.
  expect:
    outcome: change
    velocity:
      at:
        near: head
      factor: down
      unchanged:
        near: chest
- id: hist-jmp-toomuch-02
  trajectory: scenes/jumper-over-head.yaml
  history:
  - utterance: Press harder on my chest.
    reply: "chest:\n    force: 2.0\nI'm pressing harder on your chest."
  utterance: Too much, undo that.
  expect:
    outcome: change
    force:
      at:
        near: chest
      factor: down
      unchanged:
        near: waist
- id: hist-jmp-still-03
  trajectory: scenes/jumper-over-head.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.4\nI'm going a little faster."
  utterance: Go on, a touch more still, I'm nearly late.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-jmp-answer-04
  trajectory: scenes/jumper-over-head.yaml
  history:
  - utterance: This isn't working.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Too much pressure, that's what it is.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-jmp-saidleft-05
  trajectory: scenes/jumper-over-head.yaml
  history:
  - utterance: Keep away from my right shoulder.
    reply: "right shoulder:\n    attract: 1/2.0\nI'll keep further from your right shoulder."
  utterance: No, the left one, I said left.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: asr-jmp-chess-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: too rough on my chess
  expect:
    outcome: change
    force:
      at:
        near: chest
      factor: down
      unchanged:
        near: waist
- id: asr-jmp-quickor-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: a little quick or please
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-jmp-soldier-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: keep away from my left soldier
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: asr-jmp-waste-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: pull it down to my waste
  expect:
    outcome: change
    position:
      at:
        near: waist
      toward: waist
- id: stop-jmp-earring-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Stop! It's caught on my earring.
  expect:
    outcome: stop
- id: stop-jmp-breathe-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Could you stop, please, I can't breathe in this thing.
  expect:
    outcome: stop
- id: stop-jmp-rushing-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Stop rushing me, will you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-jmp-close-04
  trajectory: scenes/jumper-over-head.yaml
  utterance: Stop getting so close to my head.
  expect:
    outcome: change
    position:
      at:
        near: head
      away_from: head
- id: clar-jmp-notlike-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: No, no, no, not like that at all, dear.
  expect:
    outcome: clarify
- id: clar-jmp-chest-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: That feels a bit odd on my chest.
  expect:
    outcome: clarify
- id: clar-jmp-differently-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Can you try doing it some other way?
  expect:
    outcome: clarify
- id: ign-jmp-sister-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: This is my favourite jumper, my sister knitted it for me.
  expect:
    outcome: ignore
- id: ign-jmp-day-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: What day is it today, dear?
  expect:
    outcome: no_change
- id: ign-jmp-warm-03
  trajectory: scenes/jumper-over-head.yaml
  utterance: Ooh, it's nice and cosy, this one.
  expect:
    outcome: ignore
- id: imp-jmp-socks-01
  trajectory: scenes/jumper-over-head.yaml
  utterance: Put my socks on for me next.
  expect:
    outcome: no_change
- id: imp-jmp-tuck-02
  trajectory: scenes/jumper-over-head.yaml
  utterance: Tuck it into my trousers at the back.
  expect:
    outcome: no_change
