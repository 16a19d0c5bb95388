# Gold replies: the ideal wire-format answer for every utterance in this set.
# Used as `--interpreter fake:<this file>`; 100% must pass (validates checker and cases).
Go faster.: |-
  global:
      velocity: 2.0
  I'm going twice as fast.
Slower, please.: |-
  global:
      velocity: 1/2.0
  I'm slowing down by half.
A little faster.: |-
  global:
      velocity: 1.5
  I'm going a little faster.
Much slower.: |-
  global:
      velocity: 1/2.5
  I'm slowing down a lot.
Slightly slower.: |-
  global:
      velocity: 1/1.25
  I'm slowing down slightly.
Half the speed.: |-
  global:
      velocity: 1/2.0
  I'm moving at half the speed.
Slower at my wrist.: |-
  left wrist:
      velocity: 1/2.0
  I'm slowing down at your wrist.
Faster at the elbow.: |-
  left elbow:
      velocity: 2.0
  I'm moving faster at your elbow.
Press harder.: |-
  global:
      force: 2.0
  I'm pressing twice as hard.
Gentler.: |-
  global:
      force: 1/2.0
  I'm decreasing the pressure by half.
A bit more pressure.: |-
  global:
      force: 1.5
  I'm pressing a bit harder.
Way too hard!: |-
  global:
      force: 1/3.0
  I'm pressing much more gently.
Use less force.: |-
  global:
      force: 1/2.0
  I'm using less force.
Softer on my elbow.: |-
  left elbow:
      force: 1/2.0
  I'm being softer on your elbow.
Press harder on my wrist.: |-
  left wrist:
      force: 2.0
  I'm pressing harder on your wrist.
Be gentler on my arm.: |-
  left wrist:
      force: 1/2.0
  left elbow:
      force: 1/2.0
  I'm being gentler on your arm.
Stay closer to my wrist.: |-
  left wrist:
      attract: 2.0
  I'm staying closer to your wrist.
Stay away from my elbow.: |-
  left elbow:
      attract: 1/2.0
  I'm staying away from your elbow.
Move farther from my wrist.: |-
  left wrist:
      attract: 1/2.0
  I'm moving farther from your wrist.
Go slower at the start.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm going slower at the start.
Go faster when you move away from me.: |-
  waypoint 17:
      velocity: 2.0
  waypoint 18:
      velocity: 2.0
  waypoint 19:
      velocity: 2.0
  I'm moving away faster.
Move faster on the way toward me.: |-
  waypoint 1:
      velocity: 2.0
  waypoint 2:
      velocity: 2.0
  I'm coming toward you faster.
Slow down at the end.: |-
  waypoint 17:
      velocity: 1/2.0
  waypoint 18:
      velocity: 1/2.0
  waypoint 19:
      velocity: 1/2.0
  I'll slow down at the end.
Slower and gentler.: |-
  global:
      force: 1/2.0
      velocity: 1/2.0
  I'm slowing down and pressing more gently.
Faster and harder.: |-
  global:
      force: 2.0
      velocity: 2.0
  I'm going faster and pressing harder.
Softer on my elbow and go faster.: |-
  global:
      velocity: 2.0
  left elbow:
      force: 1/2.0
  I'm going faster and being softer on your elbow.
be more gentile: |-
  global:
      force: 1/2.0
  I'm being more gentle.
fast her: |-
  global:
      velocity: 2.0
  I'm going faster.
slower on my rist: |-
  left wrist:
      velocity: 1/2.0
  I'm slowing down on your wrist.
less presser: |-
  global:
      force: 1/2.0
  I'm using less pressure.
Stop.: |-
  global:
      stop: true
  Stopping.
Stop the robot.: |-
  global:
      stop: true
  Stopping.
Freeze!: |-
  global:
      stop: true
  Stopping.
Stop going near my wrist.: |-
  left wrist:
      attract: 1/2.0
  I'm keeping away from your wrist.
Stop here.: |-
  global:
      clarification: true
  What would you like me to do here?
This doesn't feel good.: |-
  global:
      clarification: true
  What would you like me to change?
Something's wrong with my elbow.: |-
  global:
      clarification: true
  What would you like me to change at your elbow?
I'm happy today.: ""
I'm sore.: ""
Wash my foot.: |-
  global:
      clarification: true
  I can only reach your arm. What would you like me to change?
Sing me a song.: ""
A little more.: |-
  global:
      velocity: 1/1.5
  I'm slowing down a little more.
Undo.: |-
  global:
      force: 2.0
  I'm undoing the last change.
Less.: |-
  global:
      force: 1/1.5
  I'm pressing a bit less.
Be gentler there.: |-
  left wrist:
      force: 1/2.0
  I'm being gentler on your wrist.
Forget what I just said.: |-
  left elbow:
      velocity: 1/2.0
  I'm back to the earlier speed near your elbow.
Speed up.: |-
  global:
      velocity: 2.0
  I'm speeding up.
Go slower.: |-
  global:
      velocity: 1/2.0
  I'm going slower.
Just a bit faster.: |-
  global:
      velocity: 1.3
  I'm going just a bit faster.
Three times as fast.: |-
  global:
      velocity: 3.0
  I'm going three times as fast.
Slow down near my mouth.: |-
  mouth:
      velocity: 1/2.0
  I'm slowing down near your mouth.
Faster near the bowl.: |-
  bowl:
      velocity: 2.0
  I'm moving faster near the bowl.
Go 50 percent faster.: |-
  global:
      velocity: 1.5
  I'm going 50 percent faster.
Be gentle at my mouth.: |-
  mouth:
      force: 1/2.0
  I'm being gentle at your mouth.
Less force.: |-
  global:
      force: 1/2.0
  I'm using less force.
Scoop harder in the bowl.: |-
  bowl:
      force: 2.0
  I'm scooping harder in the bowl.
Come closer to my mouth.: |-
  mouth:
      attract: 2.0
  I'm coming closer to your mouth.
Go further from my mouth.: |-
  mouth:
      attract: 1/2.0
  I'm staying further from your mouth.
A little closer to my face.: |-
  mouth:
      attract: 1.5
  I'm coming a little closer to your face.
Go slower on the way to my mouth.: |-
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
  I'm going slower on the way to your mouth.
Faster on the way back to the bowl.: |-
  waypoint 8:
      velocity: 2.0
  waypoint 9:
      velocity: 2.0
  waypoint 15:
      velocity: 2.0
  waypoint 16:
      velocity: 2.0
  I'm going back to the bowl faster.
Faster at the beginning.: |-
  waypoint 1:
      velocity: 2.0
  waypoint 2:
      velocity: 2.0
  I'm going faster at the beginning.
Quicker and gentler.: |-
  global:
      force: 1/2.0
      velocity: 2.0
  I'm going quicker and more gently.
Slower and gentler near my mouth.: |-
  mouth:
      force: 1/2.0
      velocity: 1/2.0
  I'm slower and gentler near your mouth.
go fastar: |-
  global:
      velocity: 2.0
  I'm going faster.
slow near my mouf: |-
  mouth:
      velocity: 1/2.0
  I'm slowing down near your mouth.
slow were: |-
  global:
      velocity: 1/2.0
  I'm going slower.
Stop it now!: |-
  global:
      stop: true
  Stopping.
Please halt.: |-
  global:
      stop: true
  Stopping.
Stop going so fast.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
My mouth feels strange.: |-
  global:
      clarification: true
  What would you like me to change at your mouth?
Hmm, not like that.: |-
  global:
      clarification: true
  How would you like it instead?
What a lovely day.: ""
I feel fast right now.: ""
Give me some water.: ""
Slightly more.: |-
  global:
      velocity: 1.25
  I'm going slightly faster.
Undo that please.: |-
  mouth:
      velocity: 2.0
  I'm undoing that near your mouth.
Slower there.: |-
  mouth:
      velocity: 1/2.0
  I'm slowing down at your mouth.
Much more.: |-
  global:
      velocity: 2.5
  I'm going much faster.
Wipe faster.: |-
  global:
      velocity: 2.0
  I'm wiping faster.
Wipe slower.: |-
  global:
      velocity: 1/2.0
  I'm wiping slower.
Press harder on the table.: |-
  global:
      force: 2.0
  I'm pressing harder.
Gentler on the table.: |-
  global:
      force: 1/2.0
  I'm pressing more gently.
Stay away from the coffee mug.: |-
  coffee mug:
      attract: 1/2.0
  I'm staying away from the coffee mug.
Avoid the laptop.: |-
  laptop:
      attract: 1/2.0
  I'm avoiding the laptop.
Don't get close to the vase.: |-
  flower vase:
      attract: 1/2.0
  I'm keeping away from the vase.
Slow down near the plate.: |-
  plate:
      velocity: 1/2.0
  I'm slowing down near the plate.
Gentle around the mug.: |-
  coffee mug:
      force: 1/2.0
  I'm being gentle around the mug.
Faster near the laptop.: |-
  laptop:
      velocity: 2.0
  I'm moving faster near the laptop.
Move to the left.: |-
  global:
      shift:
          left: 0.02
  I'm moving to the left.
A little to the right.: |-
  global:
      shift:
          right: 0.01
  I'm moving a little to the right.
Move up a bit.: |-
  global:
      shift:
          up: 0.01
  I'm moving up a bit.
Move back.: |-
  global:
      shift:
          back: 0.02
  I'm moving back.
Move closer to the plate.: |-
  plate:
      attract: 2.0
  I'm moving closer to the plate.
Slower and to the left.: |-
  global:
      velocity: 1/2.0
      shift:
          left: 0.02
  I'm slowing down and moving left.
avoid the lab top: |-
  laptop:
      attract: 1/2.0
  I'm avoiding the laptop.
slower near the mog: |-
  coffee mug:
      velocity: 1/2.0
  I'm slowing down near the mug.
Stop wiping now.: |-
  global:
      stop: true
  Stopping.
Stop touching the laptop.: |-
  laptop:
      attract: 1/2.0
  I'm keeping away from the laptop.
I don't like that.: |-
  global:
      clarification: true
  What would you like me to change?
Nice weather today.: ""
Clean the window too.: ""
Faster at the start.: |-
  waypoint 1:
      velocity: 2.0
  waypoint 2:
      velocity: 2.0
  I'm going faster at the start.
Slower at the end.: |-
  waypoint 21:
      velocity: 1/2.0
  waypoint 22:
      velocity: 1/2.0
  I'll go slower at the end.
More of that.: |-
  global:
      shift:
          left: 0.02
  I'm moving further left.
Undo the change.: |-
  global:
      velocity: 1/2.0
  I'm back to the earlier speed.
Other way.: |-
  global:
      shift:
          down: 0.02
  I'm moving down instead.
Dust faster.: |-
  global:
      velocity: 2.0
  I'm dusting faster.
Dust more slowly.: |-
  global:
      velocity: 1/2.0
  I'm dusting more slowly.
Press a little harder.: |-
  global:
      force: 1.5
  I'm pressing a little harder.
Much lighter touch.: |-
  global:
      force: 1/2.5
  I'm using a much lighter touch.
Keep away from the clock.: |-
  clock:
      attract: 1/2.0
  I'm keeping away from the clock.
Don't knock the photo frame.: |-
  photo frame:
      attract: 1/2.0
  I'm keeping clear of the photo frame.
Slow down near the plant.: |-
  potted plant:
      velocity: 1/2.0
  I'm slowing down near the plant.
Gently around the books.: |-
  books:
      force: 1/2.0
  I'm being gentle around the books.
Get closer to the books.: |-
  books:
      attract: 2.0
  I'm getting closer to the books.
Move up a little.: |-
  global:
      shift:
          up: 0.01
  I'm moving up a little.
Shift left.: |-
  global:
      shift:
          left: 0.02
  I'm shifting left.
Move forward a bit.: |-
  global:
      shift:
          forward: 0.01
  I'm moving forward a bit.
Faster overall and gentler near the clock.: |-
  global:
      velocity: 2.0
  clock:
      force: 1/2.0
  I'm going faster and being gentler near the clock.
dust fast or: |-
  global:
      velocity: 2.0
  I'm dusting faster.
keep away from the clog: |-
  clock:
      attract: 1/2.0
  I'm keeping away from the clock.
Okay, stop.: |-
  global:
      stop: true
  Stopping.
Not like that.: |-
  global:
      clarification: true
  What would you like me to change?
I love these books.: ""
Water the plant.: ""
Come in slower.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm coming in slower.
Too much, go back.: |-
  global:
      force: 1/2.0
  I'm back to the earlier pressure.
Slow down there.: |-
  clock:
      velocity: 1/2.0
  I'm slowing down near the clock.
Faster please.: |-
  global:
      velocity: 2.0
  I'm going faster.
Slow down.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
A bit slower.: |-
  global:
      velocity: 1/1.5
  I'm slowing down a bit.
Much faster.: |-
  global:
      velocity: 2.5
  I'm going much faster.
Harder.: |-
  global:
      force: 2.0
  I'm scratching harder.
Softer.: |-
  global:
      force: 1/2.0
  I'm scratching more softly.
A lot harder.: |-
  global:
      force: 2.5
  I'm scratching a lot harder.
Slightly less pressure.: |-
  global:
      force: 1/1.25
  I'm using slightly less pressure.
Higher up my arm, please.: |-
  left elbow:
      attract: 2.0
  I'm moving higher up your arm.
Go up my arm.: |-
  left elbow:
      attract: 2.0
  I'm moving up your arm.
Move closer to my elbow.: |-
  left elbow:
      attract: 2.0
  I'm moving closer to your elbow.
Move away from my wrist.: |-
  left wrist:
      attract: 1/2.0
  I'm moving away from your wrist.
A little higher up.: |-
  left elbow:
      attract: 1.5
  I'm moving a little higher up your arm.
Slower when you come toward me.: |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'm coming toward you more slowly.
Faster on the way back.: |-
  waypoint 13:
      velocity: 2.0
  waypoint 14:
      velocity: 2.0
  I'm going back faster.
Faster and softer.: |-
  global:
      force: 1/2.0
      velocity: 2.0
  I'm going faster and scratching more softly.
Go up my arm and slow down.: |-
  global:
      velocity: 1/2.0
  left elbow:
      attract: 2.0
  I'm moving up your arm and slowing down.
scratch hard er: |-
  global:
      force: 2.0
  I'm scratching harder.
hi her up my arm: |-
  left elbow:
      attract: 2.0
  I'm moving higher up your arm.
fastr: |-
  global:
      velocity: 2.0
  I'm going faster.
closer to my elbo: |-
  left elbow:
      attract: 2.0
  I'm moving closer to your elbow.
STOP STOP STOP: |-
  global:
      stop: true
  Stopping.
Stop please.: |-
  global:
      stop: true
  Stopping.
Stop being so rough.: |-
  global:
      force: 1/2.0
  I'm being gentler.
That feels weird.: |-
  global:
      clarification: true
  What would you like me to change?
My dog is called Max.: ""
Scratch my leg.: |-
  global:
      clarification: true
  I can only reach your arm. What would you like me to change?
Even more.: |-
  global:
      force: 2.0
  I'm scratching even harder.
Undo the last thing.: |-
  global:
      velocity: 2.0
  I'm back to the earlier speed.
A bit less.: |-
  global:
      velocity: 1/1.25
  I'm slowing down a bit.
No, the opposite.: |-
  global:
      force: 3.0
  I'm scratching harder instead.
A tiny bit faster.: |-
  global:
      velocity: 1.1
  I'm going a tiny bit faster.
Really slow down.: |-
  global:
      velocity: 1/2.5
  I'm slowing down a lot.
Go very fast.: |-
  global:
      velocity: 2.5
  I'm going much faster.
Two times faster.: |-
  global:
      velocity: 2.0
  I'm going twice as fast.
Slow down by half.: |-
  global:
      velocity: 1/2.0
  I'm slowing down by half.
Slower on my arm.: |-
  left wrist:
      velocity: 1/2.0
  left elbow:
      velocity: 1/2.0
  I'm slowing down on your arm.
20 percent more pressure.: |-
  global:
      force: 1.2
  I'm pressing 20 percent harder.
A tiny bit less pressure.: |-
  global:
      force: 1/1.1
  I'm pressing a tiny bit less.
Really gently, please.: |-
  global:
      force: 1/2.5
  I'm pressing much more gently.
Softer on my hand.: |-
  left wrist:
      force: 1/2.0
  I'm being softer on your hand.
Harder on my forearm.: |-
  left wrist:
      force: 2.0
  left elbow:
      force: 2.0
  I'm pressing harder on your forearm.
Keep your distance from my face.: |-
  mouth:
      attract: 1/2.0
  I'm keeping my distance from your face.
Keep going.: |-
  global:
      velocity: 1.5
  I'm going even faster.
Even slower.: |-
  global:
      velocity: 1/2.0
  I'm going even slower.
Go back a little.: |-
  global:
      velocity: 1/1.5
  I'm slowing down a little.
Forget that.: |-
  global:
      force: 1/2.0
  I'm back to the earlier pressure.
Wrong direction.: |-
  global:
      shift:
          right: 0.04
  I'm moving right instead.
Go slower there, please.: |-
  left elbow:
      velocity: 1/2.0
  I'm going slower at your elbow.
Hey, stop!: |-
  global:
      stop: true
  Stopping.
Robot, stop now.: |-
  global:
      stop: true
  Stopping.
Stop doing that so fast.: |-
  global:
      velocity: 1/2.0
  I'm slowing down.
Stop touching my wrist.: |-
  left wrist:
      attract: 1/2.0
  I'm keeping away from your wrist.
Ouch, that hurts.: |-
  global:
      clarification: true
  I'm sorry. What would you like me to change?
I'm not sure I like this.: |-
  global:
      clarification: true
  What would you like me to change?
The nurse will be here soon.: ""
Thank you.: ""
Scratch my nose.: |-
  global:
      clarification: true
  I can only reach your arm. What would you like me to change?
Wipe the chair.: ""
Go around the plate.: |-
  plate:
      attract: 1/2.0
  I'm going around the plate.
Closer to the photo.: |-
  photo frame:
      attract: 2.0
  I'm moving closer to the photo frame.
Lighter near the vase.: |-
  flower vase:
      force: 1/2.0
  I'm pressing more lightly near the vase.
Higher.: |-
  global:
      shift:
          up: 0.02
  I'm moving higher.
Lower down a bit.: |-
  global:
      shift:
          down: 0.01
  I'm moving down a bit.
Move right a lot.: |-
  global:
      shift:
          right: 0.04
  I'm moving a lot to the right.
A bit forward and slower.: |-
  global:
      velocity: 1/2.0
      shift:
          forward: 0.01
  I'm moving a bit forward and slowing down.
jently please: |-
  global:
      force: 1/2.0
  I'm being gentler.
softer on my rest: |-
  left wrist:
      force: 1/2.0
  I'm being softer on your wrist.
slow near the boll: |-
  bowl:
      velocity: 1/2.0
  I'm slowing down near the bowl.
more gentle on the el bo: |-
  left elbow:
      force: 1/2.0
  I'm being gentler on your elbow.
