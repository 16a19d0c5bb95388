# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: obj-chg-vel-01
  trajectory: scenes/changing-table.yaml
  utterance: A little quicker if you can, she'll be awake soon.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-chg-vel-02
  trajectory: scenes/changing-table.yaml
  utterance: Cut the speed in half.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-chg-vel-03
  trajectory: scenes/changing-table.yaml
  utterance: Take it steady near the wipes.
  expect:
    outcome: change
    velocity:
      at:
        near: baby wipes
      factor: down
      unchanged:
        near: rubber duck
- id: obj-chg-vel-04
  trajectory: scenes/changing-table.yaml
  utterance: You're crawling along, properly hurry up now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-chg-vel-05
  trajectory: scenes/changing-table.yaml
  utterance: No need to creep about by the nappies, go quicker there.
  expect:
    outcome: change
    velocity:
      at:
        near: folded nappies
      factor: up
      unchanged:
        near: rubber duck
- id: obj-chg-frc-01
  trajectory: scenes/changing-table.yaml
  utterance: Ease off the pressure a tad.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-chg-frc-02
  trajectory: scenes/changing-table.yaml
  utterance: Give it a good firm rub, there's dried sick on it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-chg-frc-03
  trajectory: scenes/changing-table.yaml
  utterance: Push harder by the cream, it's all smeared there.
  expect:
    outcome: change
    force:
      at:
        near: nappy cream
      factor: up
      unchanged:
        near: baby wipes
- id: obj-chg-frc-04
  trajectory: scenes/changing-table.yaml
  utterance: Twenty percent less force, please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.76
      - 0.84
- id: obj-chg-pos-01
  trajectory: scenes/changing-table.yaml
  utterance: Don't get so near the duck.
  expect:
    outcome: change
    position:
      at:
        near: rubber duck
      away_from: rubber duck
- id: obj-chg-pos-02
  trajectory: scenes/changing-table.yaml
  utterance: Go closer in to the lotion bottle, it's sticky round it.
  expect:
    outcome: change
    position:
      at:
        near: baby lotion
      toward: baby lotion
- id: obj-chg-pos-03
  trajectory: scenes/changing-table.yaml
  utterance: Could you keep your distance from the clean nappies?
  expect:
    outcome: change
    position:
      at:
        near: folded nappies
      away_from: folded nappies
- id: obj-chg-pos-04
  trajectory: scenes/changing-table.yaml
  utterance: Move a smidge to the right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-chg-pos-05
  trajectory: scenes/changing-table.yaml
  utterance: Lift up slightly, you're dragging.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-chg-pos-06
  trajectory: scenes/changing-table.yaml
  utterance: Come back towards me a bit, you're reaching too far.
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-chg-stage-01
  trajectory: scenes/changing-table.yaml
  utterance: Slow down as you come over to start.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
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
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
- id: obj-chg-stage-02
  trajectory: scenes/changing-table.yaml
  utterance: Once you pull away, go a bit faster.
  expect:
    outcome: change
    velocity:
      at:
      - 24
      - 25
      factor: up
      unchanged: *id001
- id: obj-chg-multi-01
  trajectory: scenes/changing-table.yaml
  utterance: Quicker and firmer, it's a quick once-over.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-chg-multi-02
  trajectory: scenes/changing-table.yaml
  utterance: Lighter by the duck but harder everywhere else.
  expect:
    outcome: change
    force:
      at:
        near: baby wipes
      factor: up
- id: obj-chg-multi-03
  trajectory: scenes/changing-table.yaml
  utterance: Shift to the left and go gentler.
  expect:
    outcome: change
    position:
      at: all
      direction: left
    force:
      at: all
      factor: down
- id: obj-chg-hist-01
  trajectory: scenes/changing-table.yaml
  history:
  - utterance: Gentler.
    reply: "global:\n    force: 1/2.0\n\nI'll press more gently."
  utterance: Even more, love.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.5
      - 0.95
- id: obj-chg-hist-02
  trajectory: scenes/changing-table.yaml
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\n\nI'm slowing down."
  utterance: Scrap that, it was nicer the way it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-chg-hist-03
  trajectory: scenes/changing-table.yaml
  history:
  - utterance: Keep away from the cream.
    reply: "nappy cream:\n    attract: 1/2.0\n\nI'll keep away from the nappy cream."
  utterance: The other way, towards it.
  expect:
    outcome: change
    position:
      at:
        near: nappy cream
      toward: nappy cream
- id: obj-chg-hist-04
  trajectory: scenes/changing-table.yaml
  history:
  - utterance: Not like that near the lotion.
    reply: "global:\n    clarification: true\n\nWhat would you like me to change near the baby lotion?"
  utterance: It's too rough.
  expect:
    outcome: change
    force:
      at:
        near: baby lotion
      factor: down
      unchanged:
        near: folded nappies
- id: obj-chg-asr-01
  trajectory: scenes/changing-table.yaml
  utterance: slow wood down by the baby wives
  expect:
    outcome: change
    velocity:
      at:
        near: baby wipes
      factor: down
      unchanged:
        near: rubber duck
- id: obj-chg-asr-02
  trajectory: scenes/changing-table.yaml
  utterance: press hard are
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-chg-asr-03
  trajectory: scenes/changing-table.yaml
  utterance: keep away from the rubber duck king
  expect:
    outcome: change
    position:
      at:
        near: rubber duck
      away_from: rubber duck
- id: obj-chg-stop-01
  trajectory: scenes/changing-table.yaml
  utterance: Please stop now, she's rolling.
  expect:
    outcome: stop
- id: obj-chg-stop-02
  trajectory: scenes/changing-table.yaml
  utterance: Stop rubbing so hard by the wipes.
  expect:
    outcome: change
    force:
      at:
        near: baby wipes
      factor: down
      unchanged:
        near: rubber duck
- id: obj-chg-stop-03
  trajectory: scenes/changing-table.yaml
  utterance: Stop there for the nappies, stay close.
  expect:
    outcome: change
    position:
      at:
        near: folded nappies
      toward: folded nappies
- id: obj-chg-clar-01
  trajectory: scenes/changing-table.yaml
  utterance: Eh, that's not what I had in mind.
  expect:
    outcome: clarify
- id: obj-chg-clar-02
  trajectory: scenes/changing-table.yaml
  utterance: Something's bothering me about the duck bit.
  expect:
    outcome: clarify
- id: obj-chg-ign-01
  trajectory: scenes/changing-table.yaml
  utterance: She's teething, poor lamb, that's why she's grumpy.
  expect:
    outcome: ignore
- id: obj-chg-ign-02
  trajectory: scenes/changing-table.yaml
  utterance: Oh, did you hear that? The kettle's boiled.
  expect:
    outcome: ignore
- id: obj-chg-imp-01
  trajectory: scenes/changing-table.yaml
  utterance: Can you pop a fresh nappy on her?
  expect:
    outcome: no_change
- id: obj-chg-imp-02
  trajectory: scenes/changing-table.yaml
  utterance: Go gentler round the bottle steriliser.
  expect:
    outcome: no_change
