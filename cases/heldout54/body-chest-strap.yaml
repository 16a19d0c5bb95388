# cases/heldout54: held-back set, never tune on it (see README.md)
cases:
- id: vel-strap-touchslower-01
  trajectory: scenes/chest-strap.yaml
  utterance: Slow down a touch, you're making me jumpy.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.5
      - 0.95
- id: vel-strap-bus-02
  trajectory: scenes/chest-strap.yaml
  utterance: You can speed it up, I've a bus to catch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-strap-leftside-03
  trajectory: scenes/chest-strap.yaml
  utterance: Go slower when you're round on my left side.
  expect:
    outcome: change
    velocity:
      at:
        near: left ribs
      factor: down
      unchanged:
        near: right ribs
- id: vel-strap-takingages-04
  trajectory: scenes/chest-strap.yaml
  utterance: This is taking forever, can you hurry it up a whole lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-strap-third-05
  trajectory: scenes/chest-strap.yaml
  utterance: Could you go about a third slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.75
- id: frc-strap-heavychest-01
  trajectory: scenes/chest-strap.yaml
  utterance: Not so heavy on my chest, please.
  expect:
    outcome: change
    force:
      at:
        near: breastbone
      factor: down
- id: frc-strap-heartbeat-02
  trajectory: scenes/chest-strap.yaml
  utterance: Press it on a bit firmer so it picks up my heartbeat.
  expect:
    outcome: change
    force:
      at:
        near: breastbone
      factor:
      - 1.05
      - 1.7
- id: frc-strap-easyright-03
  trajectory: scenes/chest-strap.yaml
  utterance: Easy on the right side of my ribs.
  expect:
    outcome: change
    force:
      at:
        near: right ribs
      factor: down
      unchanged:
        near: left ribs
- id: frc-strap-twiceashard-04
  trajectory: scenes/chest-strap.yaml
  utterance: You can press twice as hard, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: frc-strap-heavyhanded-05
  trajectory: scenes/chest-strap.yaml
  utterance: Blimey, that's far too heavy-handed.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: pos-strap-higherchest-01
  trajectory: scenes/chest-strap.yaml
  utterance: It wants to sit a bit higher up my chest.
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      direction: up
- id: pos-strap-towardtummy-02
  trajectory: scenes/chest-strap.yaml
  utterance: Lower down, more toward my tummy.
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      toward: belly button
- id: pos-strap-notsofarleft-03
  trajectory: scenes/chest-strap.yaml
  utterance: Don't come so far round onto my left ribs.
  expect:
    outcome: change
    position:
      at:
        near: left ribs
      away_from: left ribs
- id: pos-strap-furtherright-04
  trajectory: scenes/chest-strap.yaml
  utterance: Bring the strap further round towards my right side.
  expect:
    outcome: change
    position:
      at:
        near: right ribs
      toward: right ribs
- id: pos-strap-ridingup-05
  trajectory: scenes/chest-strap.yaml
  utterance: Slide it down a little, it's riding up.
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      direction: down
- id: stage-strap-rushatme-01
  trajectory: scenes/chest-strap.yaml
  utterance: Don't rush at me when you're coming in.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-strap-zipback-02
  trajectory: scenes/chest-strap.yaml
  utterance: Once it's on, you can zip back out of the way quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 10
      factor: up
      unchanged: *id001
- id: stage-strap-suddenmoves-03
  trajectory: scenes/chest-strap.yaml
  utterance: Slower as you pull away, I don't like sudden movements.
  expect:
    outcome: change
    velocity:
      at:
      - 10
      factor: down
      unchanged: *id001
- id: stage-strap-startquicker-04
  trajectory: scenes/chest-strap.yaml
  utterance: At the start you can come in a bit quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor:
      - 1.05
      - 1.7
      unchanged: *id001
- id: multi-strap-slownothard-01
  trajectory: scenes/chest-strap.yaml
  utterance: Slower and not so hard, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-strap-leftslowmiddlefirm-02
  trajectory: scenes/chest-strap.yaml
  utterance: Slower round my left side and a bit firmer in the middle.
  expect:
    outcome: change
    velocity:
      at:
        near: left ribs
      factor: down
      unchanged:
        near: right ribs
    force:
      at:
        near: breastbone
      factor:
      - 1.05
      - 1.7
- id: multi-strap-higherquicker-03
  trajectory: scenes/chest-strap.yaml
  utterance: Bit higher up and a bit quicker.
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      direction: up
    velocity:
      at: all
      factor:
      - 1.05
      - 1.7
- id: multi-strap-threeway-04
  trajectory: scenes/chest-strap.yaml
  utterance: Go slower, lighter, and stay off the right side of my ribs.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
    position:
      at:
        near: right ribs
      away_from: right ribs
- id: hist-strap-lighterstill-01
  trajectory: scenes/chest-strap.yaml
  history:
  - utterance: Press a bit lighter.
    reply: "global:\n    force: 1/1.5\nI'm pressing a little more lightly."
  utterance: Even lighter than that, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.4
      - 0.95
- id: hist-strap-forgetthat-02
  trajectory: scenes/chest-strap.yaml
  history:
  - utterance: Go round my right side slower.
    reply: "right ribs:\n    velocity: 1/2.0\nI'm slowing down round your right side."
  utterance: Scrap that last one, my side was fine as it was.
  expect:
    outcome: change
    velocity:
      at:
        near: right ribs
      factor:
      - 1.6
      - 2.5
      unchanged:
        near: left ribs
- id: hist-strap-tightleft-03
  trajectory: scenes/chest-strap.yaml
  history:
  - utterance: Hmm, no, that's not it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's too tight on my left side.
  expect:
    outcome: change
    force:
      at:
        near: left ribs
      factor: down
      unchanged:
        near: right ribs
- id: hist-strap-otherside-04
  trajectory: scenes/chest-strap.yaml
  history:
  - utterance: Be gentler on my left ribs.
    reply: "left ribs:\n    force: 1/2.0\nI'll be gentler on your left ribs."
  utterance: No, sorry, the other side.
  expect:
    outcome: change
    force:
      at:
        near: right ribs
      factor: down
- id: hist-strap-littlemore-05
  trajectory: scenes/chest-strap.yaml
  history:
  - utterance: Move it a bit lower.
    reply: "global:\n    shift:\n        down: 0.015\nI'm moving it a little lower."
  utterance: A little more, if you can.
  expect:
    outcome: change
    position:
      at:
        near: breastbone
      direction: down
- id: asr-strap-leftrips-01
  trajectory: scenes/chest-strap.yaml
  utterance: Ease of on my left rips, please.
  expect:
    outcome: change
    force:
      at:
        near: left ribs
      factor: down
- id: asr-strap-fastor-02
  trajectory: scenes/chest-strap.yaml
  utterance: You can go a bit fast or now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.7
- id: asr-strap-chess-03
  trajectory: scenes/chest-strap.yaml
  utterance: Bit more gentle on the right side of my chess.
  expect:
    outcome: change
    force:
      at:
        near: right ribs
      factor: down
- id: asr-strap-werecomein-04
  trajectory: scenes/chest-strap.yaml
  utterance: Slower were you come in.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
- id: stop-strap-cough-01
  trajectory: scenes/chest-strap.yaml
  utterance: Please stop a moment, I've got a cough coming.
  expect:
    outcome: stop
- id: stop-strap-ow-02
  trajectory: scenes/chest-strap.yaml
  utterance: Ow, ow, stop it!
  expect:
    outcome: stop
- id: stop-strap-forasec-03
  trajectory: scenes/chest-strap.yaml
  utterance: Can you just stop for a sec?
  expect:
    outcome: stop
- id: stop-strap-breastbone-04
  trajectory: scenes/chest-strap.yaml
  utterance: Stop pushing it into my breastbone so hard.
  expect:
    outcome: change
    force:
      at:
        near: breastbone
      factor: down
- id: clar-strap-notlikethat-01
  trajectory: scenes/chest-strap.yaml
  utterance: Mm, not like that.
  expect:
    outcome: clarify
- id: clar-strap-rightribs-02
  trajectory: scenes/chest-strap.yaml
  utterance: My right ribs don't feel too clever.
  expect:
    outcome: clarify
- id: clar-strap-uncomfortable-03
  trajectory: scenes/chest-strap.yaml
  utterance: Ooh, that's uncomfortable.
  expect:
    outcome: clarify
- id: ign-strap-treadmill-01
  trajectory: scenes/chest-strap.yaml
  utterance: I'm on the treadmill after this, the nurse says.
  expect:
    outcome: ignore
- id: ign-strap-coldgel-02
  trajectory: scenes/chest-strap.yaml
  utterance: Goodness, that gel's cold!
  expect:
    outcome: no_change
- id: ign-strap-grandjob-03
  trajectory: scenes/chest-strap.yaml
  utterance: You're doing a grand job, thank you.
  expect:
    outcome: ignore
- id: imp-strap-clipback-01
  trajectory: scenes/chest-strap.yaml
  utterance: Can you do the clip up at the back for me?
  expect:
    outcome: no_change
- id: imp-strap-shoulderblade-02
  trajectory: scenes/chest-strap.yaml
  utterance: Do my shoulder blade next, it's itching.
  expect:
    outcome: no_change
