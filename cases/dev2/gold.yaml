# Gold replies for dev2 (fake:FILE reply map), wire format.

"Could you maybe go a little slower, please?": |-
  global:
      velocity: 1/1.4
  I'll go a little slower.
"I think it would be nicer if you moved more slowly.": |-
  global:
      velocity: 1/2.0
  I'll move more slowly.
"Don't go so fast.": |-
  global:
      velocity: 1/2.0
  I'll slow down.
"This is too slow for me.": |-
  global:
      velocity: 2.0
  I'll go faster.
"Thirty percent faster, please.": |-
  global:
      velocity: 1.3
  I'll go a bit faster.
"Move three times as fast.": |-
  global:
      velocity: 3.0
  I'll go much faster.
"Halve your speed.": |-
  global:
      velocity: 1/2.0
  I'll go half as fast.
"A smidge faster.": |-
  global:
      velocity: 1.2
  I'll go a touch faster.
"Go way slower.": |-
  global:
      velocity: 1/3.0
  I'll go much slower.
"Take it a bit easier on the pace.": |-
  global:
      velocity: 1/1.4
  I'll slow down a little.
"Slow a bit.": |-
  global:
      velocity: 1/1.4
  I'll slow down a little.
"Not so hard, please.": |-
  global:
      force: 1/2.0
  I'll be gentler.
"There's no need to press that hard.": |-
  global:
      force: 1/2.0
  I'll press more lightly.
"You're being too rough with me.": |-
  global:
      force: 1/2.0
  I'll be gentler.
"I can barely feel the washcloth on my skin.": |-
  global:
      force: 2.0
  I'll press harder.
"Ease up just a little.": |-
  global:
      force: 1/1.4
  I'll be a little gentler.
"Double the pressure.": |-
  global:
      force: 2.0
  I'll press twice as hard.
"Press lighter by a third.": |-
  global:
      force: 1/1.5
  I'll press a bit more lightly.
"Take it easier with the pressure.": |-
  global:
      force: 1/2.0
  I'll press more lightly.
"Would you mind staying a little closer to my wrist?": |-
  left wrist:
      attract: 1.4
  I'll stay a little closer to your wrist.
"Give my elbow a bit more room.": |-
  left elbow:
      attract: 1/1.4
  I'll give your elbow more room.
"Work a bit further up my arm.": |-
  left elbow:
      attract: 1.4
  I'll move a little further up your arm.
"Go slower on the way to me.": |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'll go slower on the way to you.
"When approaching, speed up a bit.": |-
  waypoint 1:
      velocity: 1.4
  waypoint 2:
      velocity: 1.4
  I'll go a little faster on the way to you.
"Slower when leaving.": |-
  waypoint 17:
      velocity: 1/2.0
  waypoint 18:
      velocity: 1/2.0
  waypoint 19:
      velocity: 1/2.0
  I'll go slower on the way back.
"Faster at the finish.": |-
  waypoint 17:
      velocity: 2.0
  waypoint 18:
      velocity: 2.0
  waypoint 19:
      velocity: 2.0
  I'll go faster at the end.
"On the way out you can go quicker.": |-
  waypoint 17:
      velocity: 2.0
  waypoint 18:
      velocity: 2.0
  waypoint 19:
      velocity: 2.0
  I'll go quicker on the way back.
"Near my elbow go slower and press more gently.": |-
  left elbow:
      velocity: 1/2.0
      force: 1/2.0
  I'll go slower and more gently near your elbow.
"Faster and firmer at my wrist.": |-
  left wrist:
      velocity: 2.0
      force: 2.0
  I'll go faster and press harder at your wrist.
"Gentler on my wrist, and slower overall.": |-
  global:
      velocity: 1/2.0
  left wrist:
      force: 1/2.0
  I'll be gentler on your wrist and slow down.
"softer on my el bow": |-
  left elbow:
      force: 1/2.0
  I'll be softer on your elbow.
"go fast her": |-
  global:
      velocity: 2.0
  I'll go faster.
"slower near my rest": |-
  left wrist:
      velocity: 1/2.0
  I'll slow down near your wrist.
"a bit soft her near the elbow": |-
  left elbow:
      force: 1/1.4
  I'll be a little softer near your elbow.
"less pleasure on my arm please": |-
  left wrist:
      force: 1/2.0
  left elbow:
      force: 1/2.0
  I'll press more lightly on your arm.
"Reduce it slightly.": |-
  global:
      force: 1/1.2
  I'll ease off a little.
"Press harder.": |-
  global:
      force: 2.0
  I'll press harder.
"Back to the old speed, please.": |-
  global:
      velocity: 1/2.0
  I'll go back to the old speed.
"Faster.": |-
  global:
      velocity: 2.0
  I'll go faster.
"Hmm, that's too much.": |-
  global:
      velocity: 1.6
  I'll speed up a little again.
"Much slower.": |-
  global:
      velocity: 1/2.5
  I'll go much slower.
"No, the other direction.": |-
  global:
      velocity: 1/3.0
  I'll go slower instead.
"Please be a bit gentler there.": |-
  left elbow:
      force: 1/1.4
  I'll be gentler at your elbow.
"My elbow feels odd.": |-
  global:
      clarification: true
  What would you like me to change about your elbow?
"Please stop now!": |-
  global:
      stop: true
  Stopping.
"Stop scrubbing so hard.": |-
  global:
      force: 1/2.0
  I'll scrub more gently.
"Hmm, that feels kind of funny on my elbow.": |-
  global:
      clarification: true
  What would you like me to change about your elbow?
"My granddaughter is visiting tomorrow.": ""
"Wash my back as well.": |-
  global:
      clarification: true
  I can only reach your arm. What would you like me to change?
"Be softer around my wrist.": |-
  right wrist:
      force: 1/2.0
  I'll be softer around your wrist.
"Speed up by the elbow.": |-
  right elbow:
      velocity: 2.0
  I'll go faster by your elbow.
"Keep some distance from my wrist.": |-
  right wrist:
      attract: 1/2.0
  I'll keep away from your wrist.
"Go higher up my arm.": |-
  right elbow:
      attract: 2.0
  I'll move further up your arm.
"At my elbow, slower and with less pressure.": |-
  right elbow:
      velocity: 1/2.0
      force: 1/2.0
  I'll go slower and lighter at your elbow.
"Gentler on my right wrist.": |-
  right wrist:
      force: 1/2.0
  I'll be gentler on your wrist.
"Move faster as you pull away.": |-
  waypoint 17:
      velocity: 2.0
  waypoint 18:
      velocity: 2.0
  waypoint 19:
      velocity: 2.0
  I'll go faster on the way back.
"slower by my risk": |-
  right wrist:
      velocity: 1/2.0
  I'll slow down by your wrist.
"Scratch a whole lot harder.": |-
  global:
      force: 3.0
  I'll scratch much harder.
"That's not hard enough.": |-
  global:
      force: 2.0
  I'll press harder.
"You're too gentle.": |-
  global:
      force: 2.0
  I'll press harder.
"So much lighter, please.": |-
  global:
      force: 1/3.0
  I'll press much more lightly.
"I was wondering if you could press a tiny bit harder.": |-
  global:
      force: 1.15
  I'll press just a touch harder.
"Way too slow.": |-
  global:
      velocity: 3.0
  I'll go much faster.
"Just a touch quicker.": |-
  global:
      velocity: 1.2
  I'll go a touch quicker.
"Don't rush it.": |-
  global:
      velocity: 1/2.0
  I'll slow down.
"It's dragging on a bit, go quicker.": |-
  global:
      velocity: 2.0
  I'll go quicker.
"Work your way up toward my elbow.": |-
  left elbow:
      attract: 2.0
  I'll move up toward your elbow.
"Slow down as you come in.": |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'll slow down on the way to you.
"A bit faster at the very beginning.": |-
  waypoint 1:
      velocity: 1.4
  waypoint 2:
      velocity: 1.4
  I'll go a little faster at the start.
"Once you're done, go faster.": |-
  waypoint 13:
      velocity: 2.0
  waypoint 14:
      velocity: 2.0
  I'll go faster on the way back.
"Slower while heading back.": |-
  waypoint 13:
      velocity: 1/2.0
  waypoint 14:
      velocity: 1/2.0
  I'll go slower on the way back.
"scratch hard or": |-
  global:
      force: 2.0
  I'll scratch harder.
"a bit fast or": |-
  global:
      velocity: 1.4
  I'll go a little faster.
"be more jentle": |-
  global:
      force: 1/2.0
  I'll be gentler.
"Bit more please.": |-
  global:
      force: 1.4
  I'll press a little harder still.
"Harder.": |-
  global:
      force: 2.0
  I'll press harder.
"Go halfway back.": |-
  global:
      velocity: 1/1.4
  I'll slow down a little again.
"Now that's too much.": |-
  global:
      force: 1/1.6
  I'll ease off a little.
"Much harder.": |-
  global:
      force: 2.5
  I'll press much harder.
"I meant the opposite.": |-
  global:
      velocity: 3.0
  I'll go faster instead.
"Slower.": |-
  global:
      velocity: 1/2.0
  I'll go slower.
"Reduce that a little.": |-
  global:
      velocity: 1/1.2
  I'll slow down a little.
"Speed up.": |-
  global:
      velocity: 2.0
  I'll speed up.
"Halt, please.": |-
  global:
      stop: true
  Stopping.
"Stop rubbing so fast.": |-
  global:
      velocity: 1/2.0
  I'll slow down.
"That isn't quite what I wanted.": |-
  global:
      clarification: true
  What would you like me to change?
"The nurse said I should drink more water.": ""
"Take more time near my mouth.": |-
  mouth:
      velocity: 1/2.0
  I'll slow down near your mouth.
"You can be quicker in the bowl.": |-
  bowl:
      velocity: 2.0
  I'll be quicker in the bowl.
"Don't rush me.": |-
  global:
      velocity: 1/2.0
  I'll slow down.
"Fifty percent quicker would be good.": |-
  global:
      velocity: 1.5
  I'll go a bit faster.
"Go slow once you reach my mouth.": |-
  mouth:
      velocity: 1/2.0
  I'll go slower at your mouth.
"As you bring it to my mouth, go slower.": |-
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
  I'll go slower on the way to you.
"When you take the spoon away from my mouth, go faster.": |-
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
  I'll go faster on the way back.
"Quicker to begin with.": |-
  waypoint 1:
      velocity: 2.0
  waypoint 2:
      velocity: 2.0
  I'll go quicker at the start.
"Scoop more gently in the bowl.": |-
  bowl:
      force: 1/2.0
  I'll scoop more gently.
"Could you come a bit nearer to my mouth?": |-
  mouth:
      attract: 1.4
  I'll come a little closer to your mouth.
"Not so close to my lips.": |-
  mouth:
      attract: 1/2.0
  I'll keep further from your mouth.
"slow down near my mouf": |-
  mouth:
      velocity: 1/2.0
  I'll slow down near your mouth.
"go quick her": |-
  global:
      velocity: 2.0
  I'll go quicker.
"Scratch that, go back to how it was.": |-
  mouth:
      velocity: 2.0
  Undoing that.
"Slower near my mouth.": |-
  mouth:
      velocity: 1/2.0
  I'll slow down near your mouth.
"Slower still.": |-
  global:
      velocity: 1/2.0
  I'll go even slower.
"Slow down.": |-
  global:
      velocity: 1/2.0
  I'll slow down.
"Press harder in the bowl and go faster there.": |-
  bowl:
      velocity: 2.0
      force: 2.0
  I'll press harder and go faster in the bowl.
"Okay okay, stop!": |-
  global:
      stop: true
  Stopping.
"I don't like how that feels near my mouth.": |-
  global:
      clarification: true
  What would you like me to change near your mouth?
"Feed me some soup instead.": ""
"Lighter around the mug.": |-
  coffee mug:
      force: 1/2.0
  I'll press more lightly around the mug.
"Please slow down by the computer.": |-
  laptop:
      velocity: 1/2.0
  I'll slow down by the laptop.
"Steer clear of the flowers.": |-
  flower vase:
      attract: 1/2.0
  I'll keep away from the vase.
"Get a little closer to the plate.": |-
  plate:
      attract: 1.4
  I'll get a little closer to the plate.
"Shift a lot to the left.": |-
  global:
      shift:
          left: 0.04
  I'll move a lot to the left.
"Go forward a touch.": |-
  global:
      shift:
          forward: 0.01
  I'll move forward a touch.
"Go slower on the way in.": |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'll go slower on the way in.
"Lift off faster at the end.": |-
  waypoint 21:
      velocity: 2.0
  waypoint 22:
      velocity: 2.0
  I'll go faster at the end.
"gentler near the lap top": |-
  laptop:
      force: 1/2.0
  I'll be gentler near the laptop.
"avoid the vace": |-
  flower vase:
      attract: 1/2.0
  I'll avoid the vase.
"Press harder and go faster.": |-
  global:
      velocity: 2.0
      force: 2.0
  I'll press harder and go faster.
"A bit less than that.": |-
  global:
      force: 1/1.2
  I'll ease off a little.
"This table is really old.": ""
"Something's off near the plate.": |-
  global:
      clarification: true
  What would you like me to change near the plate?
"Freeze, please.": |-
  global:
      stop: true
  Stopping.
"Could you wipe more firmly?": |-
  global:
      force: 2.0
  I'll wipe more firmly.
"Be careful and gentle near the clock.": |-
  clock:
      force: 1/2.0
  I'll be gentle near the clock.
"Keep away from the potted plant.": |-
  potted plant:
      attract: 1/2.0
  I'll keep away from the plant.
"Dust faster around the books.": |-
  books:
      velocity: 2.0
  I'll dust faster around the books.
"Move down a little.": |-
  global:
      shift:
          down: 0.01
  I'll move down a little.
"A tiny bit more to the right.": |-
  global:
      shift:
          right: 0.005
  I'll move a touch to the right.
"Slower when you leave the shelf.": |-
  waypoint 16:
      velocity: 1/2.0
  waypoint 17:
      velocity: 1/2.0
  I'll go slower on the way back.
"softer by the clok": |-
  clock:
      force: 1/2.0
  I'll be softer by the clock.
"Near the photo, slower and more gently.": |-
  photo frame:
      velocity: 1/2.0
      force: 1/2.0
  I'll go slower and more gently near the photo.
"No, the opposite direction.": |-
  global:
      shift:
          right: 0.02
  I'll move to the right instead.
"Shift left.": |-
  global:
      shift:
          left: 0.02
  I'll shift left.
"Scrub harder by the stove.": |-
  stove:
      force: 2.0
  I'll scrub harder by the stove.
"Go slower around the sink.": |-
  sink:
      velocity: 1/2.0
  I'll go slower around the sink.
"Stay clear of the kettle.": |-
  kettle:
      attract: 1/2.0
  I'll stay clear of the kettle.
"Scoot over to the left a bit.": |-
  global:
      shift:
          left: 0.01
  I'll move a little to the left.
"Move it back a bit.": |-
  global:
      shift:
          back: 0.01
  I'll move back a little.
"slow down by the cutting bored": |-
  cutting board:
      velocity: 1/2.0
  I'll slow down by the cutting board.
"keep away from the kettel": |-
  kettle:
      attract: 1/2.0
  I'll keep away from the kettle.
"gentler near the sinc": |-
  sink:
      force: 1/2.0
  I'll be gentler near the sink.
"Take the approach slowly.": |-
  waypoint 1:
      velocity: 1/2.0
  waypoint 2:
      velocity: 1/2.0
  I'll approach more slowly.
"Near the fruit bowl, lighter and slower.": |-
  fruit bowl:
      velocity: 1/2.0
      force: 1/2.0
  I'll go lighter and slower near the fruit bowl.
"I'm not happy with how you do the sink.": |-
  global:
      clarification: true
  What would you like me to change near the sink?
"I made pasta on that stove last night.": ""
"Stop right there, now stop!": |-
  global:
      stop: true
  Stopping.
"If you could press a little firmer that would be great.": |-
  global:
      force: 1.4
  I'll press a little firmer.
