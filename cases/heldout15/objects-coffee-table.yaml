# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: obj-cof-vel-01
  trajectory: scenes/coffee-table.yaml
  utterance: Could you speed it up a bit? We've got people coming round at six.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-cof-vel-02
  trajectory: scenes/coffee-table.yaml
  utterance: You're dawdling, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-cof-vel-03
  trajectory: scenes/coffee-table.yaml
  utterance: Much slower, I can't keep my eye on it going that quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-cof-vel-04
  trajectory: scenes/coffee-table.yaml
  utterance: Take it down to half the speed you're doing now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: obj-cof-vel-05
  trajectory: scenes/coffee-table.yaml
  utterance: Go slower when you're passing my reading glasses.
  expect:
    outcome: change
    velocity:
      at:
        near: reading glasses
      factor: down
      unchanged:
        near: tv remote
- id: obj-cof-vel-06
  trajectory: scenes/coffee-table.yaml
  utterance: You can zip along by the magazines, they're not going anywhere.
  expect:
    outcome: change
    velocity:
      at:
        near: magazines
      factor: up
      unchanged:
        near: reading glasses
- id: obj-cof-frc-01
  trajectory: scenes/coffee-table.yaml
  utterance: Put a bit more elbow grease into it, there's a sticky ring from a mug.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-cof-frc-02
  trajectory: scenes/coffee-table.yaml
  utterance: Lighter touch, it's only veneer.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-cof-frc-03
  trajectory: scenes/coffee-table.yaml
  utterance: Scrub really hard round the remote, it's all sticky from crisps.
  expect:
    outcome: change
    force:
      at:
        near: tv remote
      factor:
      - 1.8
      - 3.0
      unchanged:
        near: reading glasses
- id: obj-cof-frc-04
  trajectory: scenes/coffee-table.yaml
  utterance: Ease off the pressure a little near the fruit bowl.
  expect:
    outcome: change
    force:
      at:
        near: fruit bowl
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: reading glasses
- id: obj-cof-pos-01
  trajectory: scenes/coffee-table.yaml
  utterance: Get in a bit closer to the remote, there's crumbs under there.
  expect:
    outcome: change
    position:
      at:
        near: tv remote
      toward: tv remote
- id: obj-cof-pos-02
  trajectory: scenes/coffee-table.yaml
  utterance: Keep clear of the fruit bowl, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at:
        near: fruit bowl
      away_from: fruit bowl
- id: obj-cof-pos-03
  trajectory: scenes/coffee-table.yaml
  utterance: Shift over to the left a touch.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-cof-pos-04
  trajectory: scenes/coffee-table.yaml
  utterance: Can you work a little further forward, nearer the far edge?
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-cof-pos-05
  trajectory: scenes/coffee-table.yaml
  utterance: You're giving my specs a wide berth, you can go right up to them.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      toward: reading glasses
- id: obj-cof-pos-06
  trajectory: scenes/coffee-table.yaml
  utterance: A tad more to the right if you would.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-cof-stage-01
  trajectory: scenes/coffee-table.yaml
  utterance: Slow down while you're coming in to the table.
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
- id: obj-cof-stage-02
  trajectory: scenes/coffee-table.yaml
  utterance: Once you've finished wiping you can head back quicker.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 21
      - 22
      factor: up
      unchanged: *id001
- id: obj-cof-stage-03
  trajectory: scenes/coffee-table.yaml
  utterance: Don't rush off afterwards, go back nice and slowly.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged: *id001
- id: obj-cof-multi-01
  trajectory: scenes/coffee-table.yaml
  utterance: Quicker, and not so heavy-handed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: down
- id: obj-cof-multi-02
  trajectory: scenes/coffee-table.yaml
  utterance: Slow down and press a bit firmer, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-cof-multi-03
  trajectory: scenes/coffee-table.yaml
  utterance: Go faster overall but keep well away from my glasses.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-cof-multi-04
  trajectory: scenes/coffee-table.yaml
  utterance: Bit more pressure round the remote, and take it slowly there too.
  expect:
    outcome: change
    force:
      at:
        near: tv remote
      factor:
      - 1.05
      - 1.8
      unchanged:
        near: reading glasses
    velocity:
      at:
        near: tv remote
      factor: down
      unchanged:
        near: reading glasses
- id: obj-cof-hist-01
  trajectory: scenes/coffee-table.yaml
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Slower still, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-cof-hist-02
  trajectory: scenes/coffee-table.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Ooh no, that's too much, put the pressure back where it was.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.47
      - 0.53
- id: obj-cof-hist-03
  trajectory: scenes/coffee-table.yaml
  history:
  - utterance: Stay away from the fruit bowl.
    reply: "fruit bowl:\n    attract: 1/2.0\nI'll stay away from the fruit bowl."
  utterance: Bit more than that, it's still too close.
  expect:
    outcome: change
    position:
      at:
        near: fruit bowl
      away_from: fruit bowl
- id: obj-cof-hist-04
  trajectory: scenes/coffee-table.yaml
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're going too fast, that's what.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-cof-hist-05
  trajectory: scenes/coffee-table.yaml
  history:
  - utterance: Go faster round the remote.
    reply: "tv remote:\n    velocity: 2.0\nI'll go faster around the remote."
  utterance: A little bit more.
  expect:
    outcome: change
    velocity:
      at:
        near: tv remote
      factor:
      - 1.05
      - 1.8
      unchanged:
        near: reading glasses
- id: obj-cof-asr-01
  trajectory: scenes/coffee-table.yaml
  utterance: Could you go fast or? It's taking ages.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-cof-asr-02
  trajectory: scenes/coffee-table.yaml
  utterance: Be gentle around the fruit ball.
  expect:
    outcome: change
    force:
      at:
        near: fruit bowl
      factor: down
      unchanged:
        near: reading glasses
- id: obj-cof-asr-03
  trajectory: scenes/coffee-table.yaml
  utterance: Don't knock my reading classes.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-cof-asr-04
  trajectory: scenes/coffee-table.yaml
  utterance: Slow down by the tee vee remote.
  expect:
    outcome: change
    velocity:
      at:
        near: tv remote
      factor: down
      unchanged:
        near: reading glasses
- id: obj-cof-asr-05
  trajectory: scenes/coffee-table.yaml
  utterance: Less pressure over by the mega zines.
  expect:
    outcome: change
    force:
      at:
        near: magazines
      factor: down
      unchanged:
        near: reading glasses
- id: obj-cof-stop-01
  trajectory: scenes/coffee-table.yaml
  utterance: Stop, stop, the dog's got his nose on the table!
  expect:
    outcome: stop
- id: obj-cof-stop-02
  trajectory: scenes/coffee-table.yaml
  utterance: Stop right now, please.
  expect:
    outcome: stop
- id: obj-cof-stop-03
  trajectory: scenes/coffee-table.yaml
  utterance: Stop going so close to my glasses.
  expect:
    outcome: change
    position:
      at:
        near: reading glasses
      away_from: reading glasses
- id: obj-cof-stop-04
  trajectory: scenes/coffee-table.yaml
  utterance: Can you stop dragging your feet?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-cof-stop-05
  trajectory: scenes/coffee-table.yaml
  utterance: Stop leaning on it so much.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-cof-clar-01
  trajectory: scenes/coffee-table.yaml
  utterance: Hmm, that's not quite how I'd go about it.
  expect:
    outcome: clarify
- id: obj-cof-clar-02
  trajectory: scenes/coffee-table.yaml
  utterance: Something's not right over by the fruit bowl.
  expect:
    outcome: clarify
- id: obj-cof-ign-01
  trajectory: scenes/coffee-table.yaml
  utterance: Did you catch the match last night?
  expect:
    outcome: ignore
- id: obj-cof-ign-02
  trajectory: scenes/coffee-table.yaml
  utterance: My grandson bought me this table, you know.
  expect:
    outcome: ignore
- id: obj-cof-imp-01
  trajectory: scenes/coffee-table.yaml
  utterance: Put the remote back in the drawer for me.
  expect:
    outcome: no_change
- id: obj-cof-imp-02
  trajectory: scenes/coffee-table.yaml
  utterance: Give the lampshade a dust while you're at it.
  expect:
    outcome: no_change
- id: obj-cof-imp-03
  trajectory: scenes/coffee-table.yaml
  utterance: Go gentler near the coasters.
  expect:
    outcome: no_change
