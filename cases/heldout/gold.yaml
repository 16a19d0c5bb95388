# Gold replies: the ideal wire-format answer for every utterance in this set.
# Used as `--interpreter fake:<this file>`; 100% must pass (validates checker and cases).
Could you pick up the pace a little?: |-
  global:
      velocity: 1.5
  I'm speeding up a little.
You're crawling, go quicker.: |-
  global:
      velocity: 2.0
  I'm moving twice as fast.
Take it easier on the speed, please.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
Way too fast for me.: |-
  global:
      velocity: 1/3.0
  I'm slowing down a lot.
Go about twenty percent slower.: |-
  global:
      velocity: 1/1.25
  I'm slowing down by about a fifth.
Move more slowly around my wrist.: |-
  left wrist:
      velocity: 1/2.0
  I'm slowing down around your wrist.
You can speed up near the elbow.: |-
  left elbow:
      velocity: 2.0
  I'm moving faster near your elbow.
Scrub a bit harder.: |-
  global:
      force: 1.5
  I'm pressing a little harder.
Ow, that's too rough.: |-
  global:
      force: 1/2.0
  I'm pressing more gently.
Press a lot harder.: |-
  global:
      force: 2.5
  I'm pressing a lot harder.
I can barely feel the cloth.: |-
  global:
      force: 2.0
  I'm pressing harder.
Be gentler over my elbow.: |-
  left elbow:
      force: 1/2.0
  I'm being gentler on your elbow.
More pressure on the wrist, please.: |-
  left wrist:
      force: 2.0
  I'm pressing harder on your wrist.
Halve the pressure.: |-
  global:
      force: 1/2.0
  I'm halving the pressure.
Stay closer to my elbow.: |-
  left elbow:
      attract: 2.0
  I'm staying closer to your elbow.
Keep away from my wrist a bit.: |-
  left wrist:
      attract: 1/1.5
  I'm keeping a little farther from your wrist.
Don't get so close to the elbow.: |-
  left elbow:
      attract: 1/2.0
  I'm keeping farther from your elbow.
Move quicker at the beginning.: |-
  waypoint 1:
      velocity: 2.0
  waypoint 2:
      velocity: 2.0
  I'm moving faster at the start.
Slow down on the way back.: |-
  waypoint 17:
      velocity: 1/2.0
  waypoint 18:
      velocity: 1/2.0
  waypoint 19:
      velocity: 1/2.0
  I'm slowing down on the way back.
While you're coming toward me, go slower.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm approaching more slowly.
At the end, when you leave, you can hurry.: |-
  waypoint 17:
      velocity: 2.0
  waypoint 18:
      velocity: 2.0
  waypoint 19:
      velocity: 2.0
  I'll leave faster at the end.
Slower and softer please.: |-
  global:
      force: 1/2.0
      velocity: 1/2.0
  I'm slowing down and pressing more gently.
Faster, but don't push as hard.: |-
  global:
      force: 1/2.0
      velocity: 2.0
  I'm speeding up and pressing more gently.
Gentle on my wrist and quicker overall.: |-
  global:
      velocity: 2.0
  left wrist:
      force: 1/2.0
  I'm speeding up and being gentler on your wrist.
be more jen tell: |-
  global:
      force: 1/2.0
  I'm being gentler.
go fast or please: |-
  global:
      velocity: 2.0
  I'm going faster.
softer on my risk: |-
  left wrist:
      force: 1/2.0
  I'm being softer on your wrist.
slow her: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
less presher: |-
  global:
      force: 1/2.0
  I'm using less pressure.
Stop!: |-
  global:
      stop: true
  Stopping now.
stop now: |-
  global:
      stop: true
  Stopping now.
Please stop.: |-
  global:
      stop: true
  Stopping now.
Stop going near my elbow.: |-
  left elbow:
      attract: 1/2.0
  I'm keeping away from your elbow.
Stop pressing so hard.: |-
  global:
      force: 1/2.0
  I'm pressing more gently.
This doesn't feel right.: |-
  global:
      clarification: true
  What would you like me to change?
Something is weird about my wrist.: |-
  global:
      clarification: true
  What would you like me to change at your wrist?
Hmm, I'm not sure about this.: |-
  global:
      clarification: true
  What would you like me to do differently?
I'm in a great mood today.: ""
My grandson is visiting tomorrow.: ""
Wash my knee too.: |-
  global:
      clarification: true
  I can only wash your arm right now. What would you like me to change?
Make the water warmer.: ""
A little more of that.: |-
  global:
      velocity: 1/1.5
  I'm slowing down a little more.
Undo that.: |-
  global:
      force: 1/2.0
  I'm going back to the earlier pressure.
No, the other way.: |-
  global:
      velocity: 1/3.0
  I'm slowing down instead.
It's too hard there.: |-
  left elbow:
      force: 1/2.0
  I'm pressing more gently on your elbow.
That's too much, a bit less.: |-
  global:
      force: 1/1.5
  I'm easing off a little.
Slow down by the wrist.: |-
  right wrist:
      velocity: 1/2.0
  I'm slowing down near your wrist.
Harder on the elbow.: |-
  right elbow:
      force: 2.0
  I'm pressing harder on your elbow.
Give my wrist some space.: |-
  right wrist:
      attract: 1/2.0
  I'm giving your wrist more room.
A touch more pressure overall.: |-
  global:
      force: 1.2
  I'm pressing slightly harder.
Around my elbow, slower and lighter.: |-
  right elbow:
      force: 1/2.0
      velocity: 1/2.0
  I'm slower and lighter around your elbow.
Hurry up a bit, I'm hungry.: |-
  global:
      velocity: 1.5
  I'm speeding up a little.
Move twice as fast.: |-
  global:
      velocity: 2.0
  I'm moving twice as fast.
You can go a lot quicker.: |-
  global:
      velocity: 2.5
  I'm going a lot faster.
Slow down when you get to my mouth.: |-
  mouth:
      velocity: 1/2.0
  I'm slowing down at your mouth.
Go faster around the bowl.: |-
  bowl:
      velocity: 2.0
  I'm moving faster at the bowl.
Reduce the speed by a third.: |-
  global:
      velocity: 1/1.5
  I'm slowing down by a third.
Gentler with the spoon at my mouth.: |-
  mouth:
      force: 1/2.0
  I'm being gentler at your mouth.
Press into the bowl harder.: |-
  bowl:
      force: 2.0
  I'm pressing harder into the bowl.
Bring the spoon closer to my mouth.: |-
  mouth:
      attract: 2.0
  I'm bringing the spoon closer to your mouth.
You're too close to my face.: |-
  mouth:
      attract: 1/2.0
  I'm staying farther from your face.
Come a little nearer to my lips.: |-
  mouth:
      attract: 1.5
  I'm coming a little closer to your mouth.
Slow down as you bring it to me.: |-
  waypoint 5:
      velocity: 1/2.0
  waypoint 6:
      velocity: 1/2.0
  waypoint 12:
      velocity: 1/2.0
  waypoint 13:
      velocity: 1/2.0
  waypoint 19:
      velocity: 1/2.0
  waypoint 20:
      velocity: 1/2.0
  I'm slowing down on the way to you.
Go faster on the way back from my mouth.: |-
  waypoint 8:
      velocity: 2.0
  waypoint 9:
      velocity: 2.0
  waypoint 15:
      velocity: 2.0
  waypoint 16:
      velocity: 2.0
  waypoint 22:
      velocity: 2.0
  waypoint 23:
      velocity: 2.0
  I'm moving faster on the way back.
At the very end, slow down.: |-
  waypoint 22:
      velocity: 1/2.0
  waypoint 23:
      velocity: 1/2.0
  I'll slow down at the end.
Faster and more gently.: |-
  global:
      force: 1/2.0
      velocity: 2.0
  I'm moving faster and more gently.
Slow down near my mouth and press less in the bowl.: |-
  mouth:
      velocity: 1/2.0
  bowl:
      force: 1/2.0
  I'm slowing down at your mouth and pressing less in the bowl.
can you go a little fast or: |-
  global:
      velocity: 1.5
  I'm going a little faster.
slower near my mouse: |-
  mouth:
      velocity: 1/2.0
  I'm slowing down near your mouth.
faster at the bole: |-
  bowl:
      velocity: 2.0
  I'm moving faster at the bowl.
Stop, stop!: |-
  global:
      stop: true
  Stopping now.
Wait, stop.: |-
  global:
      stop: true
  Stopping now.
Stop coming so close to my mouth.: |-
  mouth:
      attract: 1/2.0
  I'm staying farther from your mouth.
Something feels off at my mouth.: |-
  global:
      clarification: true
  What would you like me to change at your mouth?
I'm not comfortable.: |-
  global:
      clarification: true
  What would you like me to change?
This soup tastes nice.: ""
Tell the nurse I said hi.: ""
Add some salt.: |-
  global:
      clarification: true
  I can't do that. Is there anything about my movement you'd like changed?
More!: |-
  global:
      velocity: 2.0
  I'm going even faster.
Never mind, undo it.: |-
  mouth:
      velocity: 2.0
  I'm back to the earlier speed at your mouth.
The speed, go slower.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
Reduce that slightly.: |-
  bowl:
      force: 1/1.25
  I'm pressing slightly less in the bowl.
Wipe a little faster.: |-
  global:
      velocity: 1.5
  I'm wiping a little faster.
Slow down, you'll knock something over.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
Scrub the table harder.: |-
  global:
      force: 2.0
  I'm scrubbing harder.
Lighter strokes, please.: |-
  global:
      force: 1/2.0
  I'm wiping more lightly.
Keep clear of the mug.: |-
  coffee mug:
      attract: 1/2.0
  I'm keeping clear of the mug.
Careful, stay away from the laptop.: |-
  laptop:
      attract: 1/2.0
  I'm staying away from the laptop.
Get closer to the plate.: |-
  plate:
      attract: 2.0
  I'm moving closer to the plate.
Go slowly near the flowers.: |-
  flower vase:
      velocity: 1/2.0
  I'm going slowly near the flowers.
Press lightly around the laptop.: |-
  laptop:
      force: 1/2.0
  I'm pressing lightly around the laptop.
Shift a bit to the left.: |-
  global:
      shift:
          left: 0.01
  I'm shifting a little to the left.
Move further forward.: |-
  global:
      shift:
          forward: 0.02
  I'm moving further forward.
Move a little higher.: |-
  global:
      shift:
          up: 0.01
  I'm moving a little higher.
Over to the right by a few centimetres.: |-
  global:
      shift:
          right: 0.03
  I'm moving a few centimetres to the right.
Slow down around the mugs.: |-
  coffee mug:
      velocity: 1/2.0
  I'm slowing down around the mug.
Faster, and press harder on the plate.: |-
  global:
      velocity: 2.0
  plate:
      force: 2.0
  I'm wiping faster and pressing harder on the plate.
stay away from the lap top: |-
  laptop:
      attract: 1/2.0
  I'm staying away from the laptop.
slower near the vays: |-
  flower vase:
      velocity: 1/2.0
  I'm slowing down near the vase.
press hard her: |-
  global:
      force: 2.0
  I'm pressing harder.
Stop right now.: |-
  global:
      stop: true
  Stopping now.
Stop wiping so fast.: |-
  global:
      velocity: 1/2.0
  I'm wiping more slowly.
That's not how I wanted it.: |-
  global:
      clarification: true
  How would you like it instead?
The flowers smell lovely.: ""
Move the laptop out of the way.: |-
  global:
      clarification: true
  I can't move the laptop. What would you like me to change?
Approach the table more slowly.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm approaching the table more slowly.
Leave the table faster when you finish.: |-
  waypoint 21:
      velocity: 2.0
  waypoint 22:
      velocity: 2.0
  I'll leave the table faster at the end.
A little further.: |-
  global:
      shift:
          left: 0.01
  I'm moving a little further left.
Undo the last change.: |-
  global:
      force: 1/2.0
  I've undone the extra pressure.
Wrong way, the other direction.: |-
  global:
      shift:
          left: 0.04
  I'm moving to the left instead.
Move left and slow down.: |-
  global:
      velocity: 1/2.0
      shift:
          left: 0.02
  I'm moving left and slowing down.
Wipe the counter quicker.: |-
  global:
      velocity: 2.0
  I'm wiping faster.
Much slower, please.: |-
  global:
      velocity: 1/2.5
  I'm slowing down a lot.
Press down firmly.: |-
  global:
      force: 2.0
  I'm pressing more firmly.
Use about half the pressure.: |-
  global:
      force: 1/2.0
  I'm using half the pressure.
Keep away from the stove, it's hot.: |-
  stove:
      attract: 1/2.0
  I'm keeping away from the stove.
Wipe closer to the sink.: |-
  sink:
      attract: 2.0
  I'm wiping closer to the sink.
Be gentle on the cutting board.: |-
  cutting board:
      force: 1/2.0
  I'm being gentle on the cutting board.
Slow down by the kettle.: |-
  kettle:
      velocity: 1/2.0
  I'm slowing down by the kettle.
Don't bump the fruit.: |-
  fruit bowl:
      attract: 1/2.0
  I'm keeping away from the fruit bowl.
Move a bit more to the left.: |-
  global:
      shift:
          left: 0.01
  I'm moving a little to the left.
Shift it back a little.: |-
  global:
      shift:
          back: 0.01
  I'm shifting back a little.
A little lower.: |-
  global:
      shift:
          down: 0.01
  I'm moving a little lower.
Speed up over the board.: |-
  cutting board:
      velocity: 2.0
  I'm moving faster over the cutting board.
Slower near the sink and gentler overall.: |-
  global:
      force: 1/2.0
  sink:
      velocity: 1/2.0
  I'm pressing more gently and slowing down near the sink.
stay away from the stow: |-
  stove:
      attract: 1/2.0
  I'm staying away from the stove.
slower by the cattle: |-
  kettle:
      velocity: 1/2.0
  I'm slowing down by the kettle.
more presher please: |-
  global:
      force: 2.0
  I'm pressing harder.
stop: |-
  global:
      stop: true
  Stopping now.
Stop moving!: |-
  global:
      stop: true
  Stopping now.
Stop getting so close to the stove.: |-
  stove:
      attract: 1/2.0
  I'm keeping farther from the stove.
Hmm, that's not quite it.: |-
  global:
      clarification: true
  What would you like me to change?
I need to buy more bananas.: ""
Turn the stove off.: ""
Again.: |-
  global:
      velocity: 2.0
  I'm speeding up again.
Don't go so near.: |-
  sink:
      attract: 1/2.0
  I'm keeping farther from the sink.
Go back to how it was.: |-
  global:
      force: 2.0
  I'm back to the earlier pressure.
Approach more slowly.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm approaching more slowly.
On the way out, speed up.: |-
  waypoint 21:
      velocity: 2.0
  waypoint 22:
      velocity: 2.0
  I'll speed up on the way out.
Move right and press harder.: |-
  global:
      force: 2.0
      shift:
          right: 0.02
  I'm moving right and pressing harder.
Scratch faster.: |-
  global:
      velocity: 2.0
  I'm scratching faster.
Could you slow it down a touch?: |-
  global:
      velocity: 1/1.25
  I'm slowing down slightly.
Go three times faster.: |-
  global:
      velocity: 3.0
  I'm moving three times as fast.
Scratch harder.: |-
  global:
      force: 2.0
  I'm scratching harder.
Too light, it tickles.: |-
  global:
      force: 2.0
  I'm pressing a bit more.
Ease up on the pressure a little.: |-
  global:
      force: 1/1.5
  I'm easing off a little.
Much less force.: |-
  global:
      force: 1/2.5
  I'm using much less force.
A bit higher up my arm.: |-
  left elbow:
      attract: 1.5
  I'm moving a little further up your arm.
Move up toward my elbow.: |-
  left elbow:
      attract: 2.0
  I'm moving up toward your elbow.
The itch is further up.: |-
  left elbow:
      attract: 2.0
  I'm moving further up.
Not so close to my wrist.: |-
  left wrist:
      attract: 1/2.0
  I'm moving away from your wrist.
Scratch closer to the elbow.: |-
  left elbow:
      attract: 2.0
  I'm scratching closer to your elbow.
When you're done, move away faster.: |-
  waypoint 13:
      velocity: 2.0
  waypoint 14:
      velocity: 2.0
  I'll move away faster when I'm done.
Come in slower at the start.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'll come in more slowly.
Harder and slower.: |-
  global:
      force: 2.0
      velocity: 1/2.0
  I'm scratching harder and slower.
Go higher up the arm and scratch harder.: |-
  global:
      force: 2.0
  left elbow:
      attract: 2.0
  I'm moving up your arm and scratching harder.
scratch harter: |-
  global:
      force: 2.0
  I'm scratching harder.
hire up my arm: |-
  left elbow:
      attract: 2.0
  I'm moving higher up your arm.
closer to my el bow: |-
  left elbow:
      attract: 2.0
  I'm moving closer to your elbow.
slow down a bid: |-
  global:
      velocity: 1/1.5
  I'm slowing down a little.
Stop it.: |-
  global:
      stop: true
  Stopping now.
Halt!: |-
  global:
      stop: true
  Stopping now.
Stop scratching so fast.: |-
  global:
      velocity: 1/2.0
  I'm scratching more slowly.
I don't like how that feels.: |-
  global:
      clarification: true
  What would you like me to change?
My arm feels funny.: |-
  global:
      clarification: true
  What would you like me to change on your arm?
It's sunny outside.: ""
I'm feeling quick-witted today.: ""
Scratch my back instead.: |-
  global:
      clarification: true
  I can only reach your arm. What would you like me to change?
Just a tad more.: |-
  global:
      force: 1.25
  I'm pressing a tad more.
Put the speed back how it was.: |-
  global:
      velocity: 1/2.0
  I'm back to the earlier speed.
Less pressure there.: |-
  left wrist:
      force: 1/2.0
  I'm pressing more gently near your wrist.
Slightly less than that.: |-
  global:
      velocity: 1/1.25
  I'm slowing down slightly.
