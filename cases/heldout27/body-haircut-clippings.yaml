# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: vel-clip-rushing-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Slow down a bit, love, you're rushing me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-clip-bus-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: You can speed it up, I've got a bus to catch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-clip-head-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: Go slower when you're doing the top of my head.
  expect:
    outcome: change
    velocity:
      at:
        near: head
      factor: down
      unchanged:
        near: neck
- id: vel-clip-move-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: That's far too slow, get a move on.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-clip-rshoulder-05
  trajectory: scenes/haircut-clippings.yaml
  utterance: Take your time across my right shoulder.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: left shoulder
- id: frc-clip-scratchy-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Lighter strokes please, that brush is scratchy.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-clip-neck-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Press a touch harder at the back of my neck, there's bits stuck there.
  expect:
    outcome: change
    force:
      at:
        near: neck
      factor: up
      unchanged:
        near: left shoulder
- id: frc-clip-break-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: You can brush a lot more firmly than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-clip-tender-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: Ooh, too rough on my left shoulder, it's still tender from the fall.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: frc-clip-half-05
  trajectory: scenes/haircut-clippings.yaml
  utterance: Could you use half the pressure with the brush?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: pos-clip-left-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Shift over to the left a little, you're missing the edge.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-clip-offhead-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Keep the brush away from my head, I've only just had it styled.
  expect:
    outcome: change
    position:
      at:
        near: head
      away_from: head
- id: pos-clip-itch-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: Get right in close to the back of my neck, that's where it itches.
  expect:
    outcome: change
    position:
      at:
        near: neck
      toward: neck
- id: pos-clip-lower-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: Can you go a bit lower? You're catching my hair.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: pos-clip-front-05
  trajectory: scenes/haircut-clippings.yaml
  utterance: Come round further forward, there's hair all down the front of my shoulders.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: stage-clip-pullaway-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: When you're done and pulling away, you can go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged: &id001
      - 3
      - 5
      - 7
      - 9
      - 11
      - 12
- id: stage-clip-jump-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Come in more gently at the beginning, you gave me a fright there.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-clip-onyourway-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: On your way over to me, ease up on the speed a touch.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-clip-backaway-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: Don't whizz off like that at the end, back away more slowly.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: down
      unchanged: *id001
- id: multi-clip-slowgentle-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Bit slower and bit softer with the brush, if you don't mind, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-clip-easyneck-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Quicker overall, but go easy on my neck.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: neck
      factor: down
      unchanged:
        near: left shoulder
- id: multi-clip-rightfirm-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: A bit to the right and a bit firmer, that's it.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-clip-headshoulder-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: Take it slower over my head, and don't come so close to my left shoulder.
  expect:
    outcome: change
    velocity:
      at:
        near: head
      factor: down
      unchanged:
        near: neck
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: hist-clip-evenslower-01
  trajectory: scenes/haircut-clippings.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Hmm, slower again than that, I'm still not keeping up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-clip-putback-02
  trajectory: scenes/haircut-clippings.yaml
  history:
  - utterance: Press harder on my right shoulder.
    reply: "right shoulder:\n    force: 2.0\nI'm pressing harder on your right shoulder."
  utterance: No, I preferred it before, put that back how you had it.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: left shoulder
- id: hist-clip-otherway-03
  trajectory: scenes/haircut-clippings.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: Oops, wrong way, I wanted it going the opposite direction.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-clip-hurried-04
  trajectory: scenes/haircut-clippings.yaml
  history:
  - utterance: Hmm, that's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed, it all feels a bit hurried.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-clip-rightone-05
  trajectory: scenes/haircut-clippings.yaml
  history:
  - utterance: Be gentler on my left shoulder.
    reply: "left shoulder:\n    force: 1/2.0\nI'll be gentler on your left shoulder."
  utterance: Sorry, I meant the right one, not the left.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: neck
- id: asr-clip-showedher-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: slow down on the right showed her
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: left shoulder
- id: asr-clip-jentiller-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: a little jen tiller please
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-clip-fastor-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: can you go fast or on the way back
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged: *id001
- id: asr-clip-had-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: stay off my had please
  expect:
    outcome: change
    position:
      at:
        near: head
      away_from: head
- id: stop-clip-ear-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Stop, stop, you've caught my ear!
  expect:
    outcome: stop
- id: stop-clip-sneeze-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Stop a moment, I think I'm going to sneeze.
  expect:
    outcome: stop
- id: stop-clip-pushing-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: Stop pushing so hard on the back of my neck.
  expect:
    outcome: change
    force:
      at:
        near: neck
      factor: down
      unchanged:
        near: left shoulder
- id: stop-clip-dontstop-04
  trajectory: scenes/haircut-clippings.yaml
  utterance: Ooh, don't stop, that's lovely.
  expect:
    outcome: ignore
- id: clar-clip-dontlike-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Hmm, I don't like that much.
  expect:
    outcome: clarify
- id: clar-clip-lshoulder-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Something's not right with my left shoulder.
  expect:
    outcome: clarify
- id: clar-clip-funny-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: Ooh, that gives me a funny feeling down my back.
  expect:
    outcome: clarify
- id: ign-clip-offback-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: She's taken a lot off the back this time, hasn't she?
  expect:
    outcome: no_change
- id: ign-clip-raining-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: Is it still chucking it down outside, do you know?
  expect:
    outcome: no_change
- id: ign-clip-tea-03
  trajectory: scenes/haircut-clippings.yaml
  utterance: I'll have a nice cup of tea after this, I think.
  expect:
    outcome: ignore
- id: imp-clip-trousers-01
  trajectory: scenes/haircut-clippings.yaml
  utterance: Brush the bits off my trousers as well while you're there.
  expect:
    outcome: no_change
- id: imp-clip-eyebrows-02
  trajectory: scenes/haircut-clippings.yaml
  utterance: And give my eyebrows a trim, they're getting bushy.
  expect:
    outcome: no_change
