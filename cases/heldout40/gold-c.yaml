# cases/heldout40: held-back set, never tune on it (see README.md)
You're going at a snail's pace, love, can you get a shift on?: "global:\n    velocity: 2.0\nI'm speeding\
  \ up."
Take it a good deal slower round the guillotine, that blade's lethal.: "paper guillotine:\n    velocity:\
  \ 1/2.5\nI'm going much slower near the guillotine."
Can you knock the speed up by about twenty per cent?: "global:\n    velocity: 1.2\nI'm going twenty percent\
  \ faster."
I'd rather you didn't rush past the label printer.: "label printer:\n    velocity: 1/2.0\nI'm slowing\
  \ down by the label printer."
Put a bit more welly into it, there's toner all over.: "global:\n    force: 1.5\nI'm pressing a little\
  \ harder."
Don't lean on it so hard near the ream of paper, you'll split the wrapper.: "ream of paper:\n    force:\
  \ 1/2.0\nI'm pressing more lightly by the ream of paper."
Could you halve the pressure on the cloth?: "global:\n    force: 1/2.0\nI'm using half the pressure."
Get in closer to the hole punch, the little paper dots end up all round it.: "hole punch:\n    attract:\
  \ 2.0\nI'm wiping closer to the hole punch."
Give the photocopier a wider berth, I don't want it knocked.: "photocopier:\n    attract: 1/2.0\nI'm keeping\
  \ further from the photocopier."
Scoot over a smidge to the left.: "global:\n    shift:\n        left: 0.02\nI'm moving slightly to the\
  \ left."
Reach a little further forward, you're leaving a strip along the far edge.: "global:\n    shift:\n   \
  \     forward: 0.03\nI'm reaching a little further forward."
Could you move the whole thing a few centimetres to the right?: "global:\n    shift:\n        right: 0.03\n\
  I'm moving a few centimetres to the right."
Hover a touch higher, will you, you keep clipping the edges of things.: "global:\n    shift:\n       \
  \ up: 0.02\nI'm moving a little higher."
On your way back out you can go a fair bit quicker.: "waypoint 15:\n    velocity: 2.0\nwaypoint 16:\n\
  \    velocity: 2.0\nI'll go faster on the way back."
Come in more slowly when you first head over.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity:\
  \ 1/2.0\nI'll come in more slowly at the start."
Speed up generally, but go softer on the envelopes.: "global:\n    velocity: 2.0\nstack of envelopes:\n\
  \    force: 1/2.0\nI'm speeding up and pressing lighter on the envelopes."
Slow down, and press a bit harder while you're at it.: "global:\n    force: 1.5\n    velocity: 1/2.0\n\
  I'm slowing down and pressing a little harder."
Ease off the pressure and nudge forward slightly.: "global:\n    force: 1/2.0\n    shift:\n        forward:\
  \ 0.02\nI'm pressing lighter and moving slightly forward."
Bit more than that, if you would.: "global:\n    velocity: 1/1.3\nI'm slowing down a little more."
No, sorry, I meant the stapler, not the punch.: "hole punch:\n    force: 2.0\nstapler:\n    force: 1/2.0\n\
  I'll be gentler at the stapler instead."
Whoops, I meant the other way, sorry.: "global:\n    shift:\n        right: 0.06\nI'm moving to the right\
  \ instead."
You're rushing, just take your time with it.: "global:\n    velocity: 1/2.0\nI'm slowing down."
can you go a little fast or now please: "global:\n    velocity: 1.3\nI'm going a little faster."
less pressure by the whole punch: "hole punch:\n    force: 1/2.0\nI'm using less pressure by the hole\
  \ punch."
keep away from the gill a teen: "paper guillotine:\n    attract: 1/2.0\nI'm keeping away from the guillotine."
slow down buy the photo copy are: "photocopier:\n    velocity: 1/2.0\nI'm slowing down by the photocopier."
Stop, stop, you've caught the paper!: "global:\n    stop: true\nI'm stopping."
Hang on, stop for a second please.: "global:\n    stop: true\nI'm stopping."
Stop dragging it so hard over the label printer.: "label printer:\n    force: 1/2.0\nI'm pressing lighter\
  \ over the label printer."
Hmm, that's not really what I had in mind for the worktop.: "global:\n    clarification: true\nWhat would\
  \ you like me to change?"
Something about the way you're doing the envelopes bothers me.: "global:\n    clarification: true\nWhat\
  \ would you like me to change at the envelopes?"
Ooh, I don't know about that, you know.: "global:\n    clarification: true\nWhat would you like me to\
  \ do differently?"
That copier's been jammed since Tuesday, typical.: ''
Did anyone order more staples, do you know?: ''
Give the kettle a quick wipe while you're over there.: ''
Can you do round the shredder as well?: ''
This is painfully slow, speed it up.: "global:\n    velocity: 2.0\nI'm speeding up."
Slow right down over by the mixer, the knobs are fiddly.: "mixer:\n    velocity: 1/2.5\nI'm going much\
  \ slower by the mixer."
Make it one and a half times the speed you're doing now.: "global:\n    velocity: 1.5\nI'm going one and\
  \ a half times as fast."
You could zip along a bit quicker near the headphones, there's not much there.: "headphones:\n    velocity:\
  \ 1.5\nI'm going a little faster near the headphones."
You're barely touching it, press a little harder.: "global:\n    force: 1.3\nI'm pressing a little harder."
Go really gently over the turntables, they scratch easily.: "left turntable:\n    force: 1/3.0\nright\
  \ turntable:\n    force: 1/3.0\nI'm being very gentle over the turntables."
Could you use about a third less pressure?: "global:\n    force: 1/1.5\nI'm using a third less pressure."
Get right in close to the microphone, there's dust round the base.: "microphone:\n    attract: 2.0\nI'm\
  \ dusting closer to the microphone."
Steer clear of the water bottle, the lid's not on properly.: "water bottle:\n    attract: 1/2.0\nI'm keeping\
  \ clear of the water bottle."
Pull it back a bit, you're reaching too far.: "global:\n    shift:\n        back: 0.03\nI'm pulling back\
  \ a little."
Shift everything an inch or so to the right.: "global:\n    shift:\n        right: 0.025\nI'm moving about\
  \ an inch to the right."
Go up a little, you're catching the cables.: "global:\n    shift:\n        up: 0.02\nI'm moving up a little."
Don't get so close to the record box.: "record box:\n    attract: 1/2.0\nI'm keeping further from the\
  \ record box."
Take it slower on the way in, you came at it a bit fast.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint\
  \ 2:\n    velocity: 1/2.0\nI'll come in more slowly."
Once you've finished and you're pulling away, hurry up a bit.: "waypoint 15:\n    velocity: 1.5\nwaypoint\
  \ 16:\n    velocity: 1.5\nI'll go a little faster as I move away."
Lighter and a bit quicker, please.: "global:\n    force: 1/2.0\n    velocity: 1.3\nI'm pressing lighter\
  \ and going a little faster."
Go slower round the headphones and stay further off the mixer.: "headphones:\n    velocity: 1/2.0\nmixer:\n\
  \    attract: 1/2.0\nI'm slowing down at the headphones and keeping away from the mixer."
Speed up and move a little to the left.: "global:\n    velocity: 2.0\n    shift:\n        left: 0.02\n\
  I'm speeding up and moving a little to the left."
Actually, undo that.: "global:\n    force: 1/1.5\nI'm going back to the pressure I had before."
Even more than that, honestly.: "water bottle:\n    velocity: 1/2.0\nI'm slowing down even more at the\
  \ water bottle."
You're pushing down too much.: "global:\n    force: 1/2.0\nI'm pressing more lightly."
Oh no, I meant the right one.: "left turntable:\n    attract: 1/2.0\nright turntable:\n    attract: 2.0\n\
  I'm staying closer to the right turntable instead."
slow down around the mix a: "mixer:\n    velocity: 1/2.0\nI'm slowing down around the mixer."
be more jen tell with the head phones: "headphones:\n    force: 1/2.0\nI'm being gentler with the headphones."
stay away from the wreck or box: "record box:\n    attract: 1/2.0\nI'm staying away from the record box."
press hard are on the left turn table: "left turntable:\n    force: 2.0\nI'm pressing harder on the left\
  \ turntable."
Stop! The headphones are sliding off.: "global:\n    stop: true\nI'm stopping."
Right, that's enough, please stop.: "global:\n    stop: true\nI'm stopping."
Stop going so near the microphone, you'll knock it.: "microphone:\n    attract: 1/2.0\nI'm keeping further\
  \ from the microphone."
No, no, no, that's all gone wrong.: "global:\n    clarification: true\nWhat would you like me to change?"
It looks a bit odd round the record box.: "global:\n    clarification: true\nWhat would you like me to\
  \ change around the record box?"
Mm, not sure I like that.: "global:\n    clarification: true\nWhat would you like me to do differently?"
This set tonight is going to be massive.: ''
Is the bass too loud in here or is it just me?: ''
Give the laptop screen a wipe too.: ''
Dust the speaker stacks behind you as well.: ''
