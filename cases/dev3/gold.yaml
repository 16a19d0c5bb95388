# gold replies for cases/dev3 (utterance -> raw reply, paper wire format)
Put some elbow grease into it.: "global:\n    force: 2.0\nSure, I'll press harder."
Less oomph please.: "global:\n    force: 1/2.0\nGot it, I'll press more lightly."
Not so much welly, please.: "global:\n    force: 1/2.0\nSure, I'll be gentler."
Put your back into it.: "global:\n    force: 2.0\nI'll press harder."
Use kid gloves on my wrist.: "left wrist:\n    force: 1/2.0\nOkay, I'll be gentler around your wrist."
You're barely touching me.: "global:\n    force: 2.0\nI'll press harder."
Have a bit more vigour.: "global:\n    force: 1.4\nGot it, I'll press a little harder."
Easy with the spoon.: "global:\n    force: 1/2.0\nOkay, I'll press more lightly."
Quicker and with more oomph.: "global:\n    force: 2.0\n    velocity: 2.0\nSure, I'll go faster and press\
  \ harder."
There's no rush.: "global:\n    velocity: 1/2.0\nGot it, I'll slow down."
Don't rush on my account.: "global:\n    velocity: 1/2.0\nSure, I'll go slower."
Speed it along a bit.: "global:\n    velocity: 1.4\nI'll go a little faster."
Slow her down.: "global:\n    velocity: 1/2.0\nOkay, I'll go slower."
Head back slower.: "waypoint 8:\n    velocity: 1/2.0\nwaypoint 9:\n    velocity: 1/2.0\nwaypoint 15:\n\
  \    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\nwaypoint 22:\n    velocity: 1/2.0\nwaypoint\
  \ 23:\n    velocity: 1/2.0\nI'll take it more slowly on the way back."
After the final spoonful, come back faster.: "waypoint 22:\n    velocity: 2.0\nwaypoint 23:\n    velocity:\
  \ 2.0\nSure, I'll move more quickly on the way back."
That doesn't look right to me.: "global:\n    clarification: true\nWhat would you like me to change?"
I don't know about this.: "global:\n    clarification: true\nWhat should I do differently?"
Eh, I'm not sure about that.: "global:\n    clarification: true\nHow can I make this better for you?"
Whoa, steady on.: "global:\n    clarification: true\nWhat should I do differently?"
I've been feeling much better this week.: ''
I have been waiting for this all week.: ''
Okay, that's better.: ''
Keep it up.: ''
Can you make the soup hotter?: ''
That's hitting my chin.: "mouth:\n    attract: 1/2.0\nGot it, I'll give your chin more room."
Stay a long way from my elbow.: "left elbow:\n    attract: 1/2.0\nOkay, I'll give your elbow more room."
Cease.: "global:\n    stop: true\nStopping now."
Take the board a touch slower.: "global:\n    velocity: 1/1.2\nI'll go just a touch slower."
Press harder on the shelf.: "global:\n    force: 2.0\nOkay, I'll press more firmly."
Be gentle near the printer.: "global:\n    clarification: true\nI can't find the printer on this path.\
  \ What would you like me to do?"
Keep off the tool box.: "toolbox:\n    attract: 1/2.0\nOkay, I'll give the toolbox more room."
Quit bearing down near the vise.: "vise:\n    force: 1/2.0\nOkay, I'll be gentler around the vise."
You're knocking the vase.: "flower vase:\n    attract: 1/2.0\nSure, I'll keep further away from the flower\
  \ vase."
Make the tea hotter.: ''
Go further up my leg.: "left knee:\n    attract: 2.0\nOkay, I'll move further up toward your knee."
Gentler on my calf.: "left calf:\n    force: 1/2.0\nI'll press more lightly around your calf."
You're too close to my kneecap.: "left knee:\n    attract: 1/2.0\nOkay, I'll give your kneecap more room."
Slower on my calves.: "left calf:\n    velocity: 1/2.0\nGot it, I'll take it more slowly around your calves."
Lower down, please.: "left foot:\n    attract: 2.0\nGot it, I'll move further down toward your foot."
Stop polishing.: "global:\n    stop: true\nStopping now."
Stop rushing.: "global:\n    velocity: 1/2.0\nSure, I'll take it more slowly."
Watch out for the switch!: "global:\n    clarification: true\nWhat would you like me to change about the\
  \ light switch?"
Nice and shiny.: ''
Push into the mirror a bit more.: "global:\n    force: 1.4\nSure, I'll press a little more firmly."
Slower when you come off the mirror.: "waypoint 12:\n    velocity: 1/2.0\nwaypoint 13:\n    velocity:\
  \ 1/2.0\nOkay, I'll take it more slowly on the way back."
Go a bit higher.: "global:\n    shift:\n        up: 0.01\nGot it, I'll move up a little."
Move over to the left a bit.: "global:\n    shift:\n        left: 0.01\nSure, I'll move to the left a\
  \ little."
Not so close to the soap pump.: "soap dispenser:\n    attract: 1/2.0\nI'll keep further away from the\
  \ soap dispenser."
Go fastest.: "global:\n    velocity: 3.0\nGot it, I'll move much more quickly."
Lightest touch possible.: "global:\n    force: 1/2.0\nGot it, I'll be gentler."
Its to quick.: "global:\n    velocity: 1/2.0\nOkay, I'll take it more slowly."
Pressure's to high.: "global:\n    force: 1/2.0\nSure, I'll press more lightly."
A fraction slower.: "global:\n    velocity: 1/1.2\nOkay, I'll go just a touch slower."
Slower when you scoop.: "bowl:\n    velocity: 1/2.0\nGot it, I'll take it more slowly around the bowl."
Don't wait so long at my mouth.: "mouth:\n    velocity: 2.0\nOkay, I'll go faster around your mouth."
I have to lean forward to get the food.: "mouth:\n    attract: 2.0\nOkay, I'll move closer to your mouth."
I have to go to the toilet later.: ''
Keep away from the hob.: "stove:\n    attract: 1/2.0\nI'll keep further away from the stove."
You've missed a spot near the sink.: "sink:\n    attract: 2.0\nI'll stay closer to the sink."
You missed a bit.: "global:\n    clarification: true\nWhat would you like me to change?"
No, I meant slower.: "global:\n    velocity: 1/3.0\nGot it, I'll slow down."
Not my wrist, my elbow.: "left wrist:\n    velocity: 1/2.0\nleft elbow:\n    velocity: 2.0\nOkay, I'll\
  \ go faster around your elbow."
Sorry, I meant the wrist.: "left elbow:\n    force: 2.0\nleft wrist:\n    force: 1/2.0\nOkay, I'll press\
  \ more lightly around your wrist."
Back off a bit.: "left elbow:\n    attract: 1/1.4\nSure, I'll keep a little further away from your elbow."
Move 3 centimetres to the left.: "global:\n    shift:\n        left: 0.03\nGot it, I'll move to the left."
Move 2 mm left.: "global:\n    shift:\n        left: 0.002\nGot it, I'll move to the left."
Quarter speed.: "global:\n    velocity: 1/3.0\nGot it, I'll go much slower."
Thanks, you may stop now.: "global:\n    stop: true\nStopping now."
Right, time to stop.: "global:\n    stop: true\nStopping now."
You can stop rushing.: "global:\n    velocity: 1/2.0\nOkay, I'll take it more slowly."
It isn't getting all the way up to my elbow.: "left elbow:\n    attract: 2.0\nI'll stay closer to your\
  \ elbow."
You haven't reached my wrist yet.: "left wrist:\n    attract: 2.0\nOkay, I'll move closer to your wrist."
Slow down a lot, I can't keep up with you.: "global:\n    velocity: 1/2.5\nI'll go much slower."
Can you heat my soup up?: ''
My son set the robot up for me.: ''
Slower, and not so close to my elbow.: "global:\n    velocity: 1/2.0\nleft elbow:\n    attract: 1/2.0\n\
  Got it, I'll slow down and keep further away from your elbow."
Less forced on my mouth.: "mouth:\n    force: 1/2.0\nI'll be gentler around your mouth."
Properly scrub my knee.: "left knee:\n    force: 2.0\nOkay, I'll press harder around your knee."
Go easy on my need.: "left knee:\n    force: 1/2.0\nOkay, I'll press more lightly around your knee."
Get right in under the laptop, it's dusty.: "laptop:\n    attract: 2.0\nOkay, I'll move closer to the\
  \ laptop."
Work closer to my end.: "global:\n    shift:\n        back: 0.02\nOkay, I'll move back."
Hmm, I'm not too fond of that.: "global:\n    clarification: true\nHow can I make this better for you?"
That isn't working for me.: "global:\n    clarification: true\nHow can I make this better for you?"
Something's slightly wrong near the plate.: "global:\n    clarification: true\nHow can I make this better\
  \ for the plate?"
Go steady near my wrist.: "left wrist:\n    velocity: 1/2.0\nSure, I'll go slower around your wrist."
The postman is late again.: ''
There's a spider on the ceiling.: ''
Directly on my wrist.: "left wrist:\n    attract: 2.0\nSure, I'll stay closer to your wrist."
It's not quite right at my wrist.: "global:\n    clarification: true\nWhat should I do differently with\
  \ your wrist?"
Don't hurry toward me.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nGot it, I'll\
  \ slow down on the way to you."
Head back up to my mouth more slowly.: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\n\
  waypoint 12:\n    velocity: 1/2.0\nwaypoint 13:\n    velocity: 1/2.0\nwaypoint 19:\n    velocity: 1/2.0\n\
  waypoint 20:\n    velocity: 1/2.0\nSure, I'll take it more slowly on the way to you."
Slower all along it.: "global:\n    velocity: 1/2.0\nGot it, I'll take it more slowly."
You're barely reaching me.: "left wrist:\n    attract: 2.0\nleft elbow:\n    attract: 2.0\nGot it, I'll\
  \ move closer to your wrist."
You're crowding me.: "left wrist:\n    attract: 1/2.0\nleft elbow:\n    attract: 1/2.0\nGot it, I'll give\
  \ your wrist more room."
Less on my wrist, more on my elbow.: "left wrist:\n    attract: 1/2.0\nleft elbow:\n    attract: 2.0\n\
  Okay, I'll give your wrist more room and stay closer to your elbow."
Wash higher up.: "left shoulder:\n    attract: 2.0\nOkay, I'll move further up toward your shoulder."
Clean a bit lower down.: "left wrist:\n    attract: 1.4\nSure, I'll move a little further down toward\
  \ your wrist."
Don't hang about near my elbow.: "left elbow:\n    velocity: 2.0\nOkay, I'll go faster around your elbow."
Every time you get to my wrist, slow down.: "left wrist:\n    velocity: 1/2.0\nGot it, I'll go slower\
  \ around your wrist."
Gentler each time you come back to my wrist.: "left wrist:\n    force: 1/2.0\nOkay, I'll use less pressure\
  \ around your wrist."
The queue at the chemist was so slow.: ''
Everybody rushes so much these days.: ''
That's a soft towel.: ''
My son is under a lot of pressure.: ''
Your arm is going too fast.: "global:\n    velocity: 1/2.0\nOkay, I'll take it more slowly."
The last pass was too quick.: "global:\n    velocity: 1/2.0\nSure, I'll take it more slowly."
Meh.: "global:\n    clarification: true\nWhat should I do differently?"
It feels kind of funny.: "global:\n    clarification: true\nWhat would you like me to change?"
Not quite there yet.: "global:\n    clarification: true\nHow can I make this better for you?"
Could you try a different way?: "global:\n    clarification: true\nWhat would you like me to change?"
This is irritating my skin.: "global:\n    clarification: true\nWhat should I do differently?"
That's a funny story.: ''
Go towards the bottom.: "global:\n    shift:\n        down: 0.02\nOkay, I'll move down."
Move toward the left side of the mirror.: "global:\n    shift:\n        left: 0.02\nOkay, I'll move to\
  \ the left."
Faster across the top.: "global:\n    velocity: 2.0\nGot it, I'll move more quickly."
Hmm, perhaps not.: "global:\n    force: 1/2.0\nUndoing that, I'll use less pressure."
On second thoughts, no.: "global:\n    velocity: 2.0\nSure, I'll move more quickly to undo that."
Gentler on my upper back, please.: "left shoulder blade:\n    force: 1/2.0\nright shoulder blade:\n  \
  \  force: 1/2.0\nI'll use less pressure around your upper back."
Lower, into the small of my back.: "lower back:\n    attract: 2.0\nI'll move further down toward your\
  \ small of my back."
Press harder on my back.: "global:\n    force: 2.0\nSure, I'll press more firmly."
Lighter at the back of my neck.: "neck:\n    force: 1/2.0\nI'll be gentler around your neck."
When you're done, pull away nice and slowly.: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 9:\n    velocity:\
  \ 1/2.0\nwaypoint 13:\n    velocity: 1/2.0\nwaypoint 17:\n    velocity: 1/2.0\nwaypoint 18:\n    velocity:\
  \ 1/2.0\nwaypoint 19:\n    velocity: 1/2.0\nI'll take it more slowly on the way back."
softer on my next: "neck:\n    force: 1/2.0\nI'll press more lightly around your neck."
You're digging into my shoulder.: "left shoulder:\n    force: 1/2.0\nright shoulder:\n    force: 1/2.0\n\
  I'll press more lightly around your shoulder."
My elbow's sore, gentler there please.: "left elbow:\n    force: 1/2.0\nI'll be gentler around your elbow."
Faster at my wrist, it's not sore there.: "left wrist:\n    velocity: 2.0\nGot it, I'll go faster around\
  \ your wrist."
Move over to the left.: "global:\n    shift:\n        left: 0.02\nGot it, I'll move to the left."
A bit quicker please, the water is getting cold on my skin.: "global:\n    velocity: 1.4\nI'll go a little\
  \ faster."
Give the plate area a good scrub.: "plate:\n    force: 2.0\nI'll use more pressure around the plate."
Don't push the spoon in so hard.: "global:\n    force: 1/2.0\nOkay, I'll use less pressure."
little fast her: "global:\n    velocity: 1.4\nI'll go a little faster."
Carry on, you're doing fine.: ''
Load more food onto the spoon.: ''
Keep further from them.: "flower vase:\n    attract: 1/2.0\nI'll keep further away from the flower vase."
That's too much, take it back down a little.: "global:\n    velocity: 1/1.2490659742048251\nGot it, I'll\
  \ go just a touch slower."
slowdown by the vase: "flower vase:\n    velocity: 1/2.0\nSure, I'll slow down around the flower vase."
Those hospital gowns are always so scratchy.: ''
Go easy near the laptop, you're zooming past it.: "laptop:\n    velocity: 1/2.0\nGot it, I'll take it\
  \ more slowly around the laptop."
Could you turn the bedroom radio down?: ''
Not right on the elbow, please.: "left elbow:\n    attract: 1/2.0\nI'll keep further away from your elbow."
That's not exactly where I meant.: "global:\n    clarification: true\nWhat should I do differently?"
I'm not sure that's helping.: "global:\n    clarification: true\nCould you tell me more about what you'd\
  \ like?"
Oh, that's my son at the window.: ''
Softer each time the cloth comes down onto me.: "waypoint 3:\n    force: 1/2.0\nwaypoint 7:\n    force:\
  \ 1/2.0\nwaypoint 11:\n    force: 1/2.0\nwaypoint 15:\n    force: 1/2.0\nI'll be gentler on the way\
  \ to you."
Press lighter during the very first stroke.: "waypoint 3:\n    force: 1/2.5\nwaypoint 4:\n    force: 1/2.5\n\
  I'll press much more lightly while I'm working."
Go slower on the last pass.: "waypoint 15:\n    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\nOkay,\
  \ I'll slow down while I'm working."
Slow down round the hand cream.: "hand cream:\n    velocity: 1/2.0\nI'll slow down around the hand cream."
Not so hard on the wood, please.: "global:\n    force: 1/2.0\nGot it, I'll be gentler."
press lesson the plate: "plate:\n    force: 1/2.0\nSure, I'll use less pressure around the plate."
The vase was a gift from my sister.: ''
Lean on it a bit by the plate.: "plate:\n    force: 1.4\nI'll press a little more firmly around the plate."
A little more that way.: "global:\n    shift:\n        right: 0.004854268271702418\nGot it, I'll move\
  \ to the right even more."
Gentler by the plate, and keep further from it too.: "plate:\n    attract: 1/2.0\n    force: 1/2.0\nSure,\
  \ I'll press more lightly around the plate and keep further away from the plate."
Take the trip over a bit faster.: "waypoint 1:\n    velocity: 1.4\nwaypoint 2:\n    velocity: 1.4\nOkay,\
  \ I'll move a little more quickly on the way to you."
Go slower when you move off at the end.: "waypoint 17:\n    velocity: 1/2.0\nwaypoint 18:\n    velocity:\
  \ 1/2.0\nwaypoint 19:\n    velocity: 1/2.0\nOkay, I'll slow down on the way back."
Be quicker getting to me.: "waypoint 1:\n    velocity: 2.0\nwaypoint 2:\n    velocity: 2.0\nSure, I'll\
  \ pick up the pace on the way to you."
There's too much pressing on it.: "left elbow:\n    force: 1/2.5\nGot it, I'll press much more lightly\
  \ around your elbow."
Quit pushing on my wrist so much.: "left wrist:\n    force: 1/3.0\nSure, I'll be much gentler around your\
  \ wrist."
I'm not sure I like this at my elbow.: "global:\n    clarification: true\nWhat should I do differently\
  \ with your elbow?"
Firmer on the elbow, the skin's dry there.: "left elbow:\n    force: 2.0\nSure, I'll press harder around\
  \ your elbow."
You're rather close to my wrist.: "left wrist:\n    attract: 1/2.0\nI'll keep further away from your wrist."
Keep the spoon a little further back from my lips.: "mouth:\n    attract: 1/1.4\nGot it, I'll give your\
  \ lips a little more room."
You can whizz along by the laptop.: "laptop:\n    velocity: 2.0\nGot it, I'll go faster around the laptop."
You keep stopping short of my elbow.: "left elbow:\n    attract: 2.0\nSure, I'll stay closer to your elbow."
Lift off more slowly at the end.: "waypoint 15:\n    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\n\
  waypoint 17:\n    velocity: 1/2.0\nGot it, I'll go slower toward the end."
More nails, please.: "global:\n    force: 2.0\nOkay, I'll press more firmly."
Just to one side.: "global:\n    clarification: true\nWhat should I do differently?"
Take longer in between mouthfuls.: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\n\
  waypoint 8:\n    velocity: 1/2.0\nwaypoint 9:\n    velocity: 1/2.0\nwaypoint 12:\n    velocity: 1/2.0\n\
  waypoint 13:\n    velocity: 1/2.0\nwaypoint 15:\n    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\n\
  waypoint 19:\n    velocity: 1/2.0\nwaypoint 20:\n    velocity: 1/2.0\nwaypoint 22:\n    velocity: 1/2.0\n\
  waypoint 23:\n    velocity: 1/2.0\nOkay, I'll slow down in between."
Give me a moment between spoonfuls.: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\n\
  waypoint 8:\n    velocity: 1/2.0\nwaypoint 9:\n    velocity: 1/2.0\nwaypoint 12:\n    velocity: 1/2.0\n\
  waypoint 13:\n    velocity: 1/2.0\nwaypoint 15:\n    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\n\
  waypoint 19:\n    velocity: 1/2.0\nwaypoint 20:\n    velocity: 1/2.0\nwaypoint 22:\n    velocity: 1/2.0\n\
  waypoint 23:\n    velocity: 1/2.0\nI'll slow down in between."
Oops, it's dripping.: "global:\n    clarification: true\nCould you tell me more about what you'd like?"
Okay, please stop washing me now.: "global:\n    stop: true\nStopping now."
Something isn't right about how it's moving near my elbow.: "global:\n    clarification: true\nHow can\
  \ I make this better for your elbow?"
Could you sing while you're down there?: ''
Hmm, not really like that.: "global:\n    clarification: true\nHow can I make this better for you?"
That's not the way my nurse does it.: "global:\n    clarification: true\nCould you tell me more about\
  \ what you'd like?"
Careful with my elbow, it's been sore.: "left elbow:\n    force: 1/2.0\nOkay, I'll use less pressure around\
  \ your elbow."
Press the spoon onto my lips a bit more.: "mouth:\n    force: 1.4\nGot it, I'll press a little harder\
  \ around your lips."
No, leave it how you had it before.: "global:\n    velocity: 1/2.0\nSure, I'll slow down to undo that."
You're skimming past the plate, get in close to it.: "plate:\n    attract: 2.0\nI'll stay closer to the\
  \ plate."
You're right on my wrist bone, not so close.: "left wrist:\n    attract: 1/2.0\nOkay, I'll give your wrist\
  \ more room."
It comes over to me a bit too fast.: "waypoint 1:\n    velocity: 1/1.4\nwaypoint 2:\n    velocity: 1/1.4\n\
  I'll take it a little more slowly on the way to you."
Go slower scooping it up.: "bowl:\n    velocity: 1/2.0\nOkay, I'll slow down around the bowl."
keep a way from the vase: "flower vase:\n    attract: 1/2.0\nOkay, I'll give the flower vase more room."
Slower near the vase, it tips if you hurry past.: "flower vase:\n    velocity: 1/2.0\nOkay, I'll go slower\
  \ around the flower vase."
My physio says I should stretch more.: ''
Firmer along my thigh.: "right thigh:\n    force: 2.0\nSure, I'll press harder around your thigh."
Move over to the left a touch.: "global:\n    shift:\n        left: 0.005\nOkay, I'll move to the left\
  \ a touch."
Push the iron along more slowly.: "global:\n    velocity: 1/2.0\nOkay, I'll slow down."
Can you slow the whole lot down a bit?: "global:\n    velocity: 1/1.4\nSure, I'll go a little slower."
Gentler, and not quite so close to my elbow.: "global:\n    force: 1/2.0\nleft elbow:\n    attract: 1/2.5\n\
  Sure, I'll keep much further away from your elbow and press more lightly."
Something about how it moves feels odd.: "global:\n    clarification: true\nWhat should I do differently?"
It's all just a bit slow.: "global:\n    velocity: 1.4\nGot it, I'll move a little more quickly."
Barely any pressure on my wrist, please.: "left wrist:\n    force: 1/3.0\nGot it, I'll use a lot less\
  \ pressure around your wrist."
My elbow feels rather peculiar.: "global:\n    clarification: true\nWhat would you like me to change about\
  \ your elbow?"
softer on the plait: "plate:\n    force: 1/2.0\nGot it, I'll use less pressure around the plate."
Stop there please, I have to move the plate.: "global:\n    stop: true\nStopping now."
Did you watch the match on the radio yesterday?: ''
Could you plump up the cushions after?: ''
Halve the speed on my arm.: "global:\n    velocity: 1/2.0\nI'll go half as fast."
little more soft her: "global:\n    force: 1/1.4\nI'll use a little less pressure."
Slower round my elbow.: "left elbow:\n    velocity: 1/2.0\nI'll go slower around your elbow."
Stop scrubbing so hard by the plate.: "plate:\n    force: 1/2.0\nSure, I'll press more lightly around\
  \ the plate."
Hug the laptop a bit more closely.: "laptop:\n    attract: 1.4\nSure, I'll stay a little closer to the\
  \ laptop."
A little firmer down by the plate.: "plate:\n    force: 1.4\nSure, I'll press a little harder around the\
  \ plate."
My nephew is popping round this evening.: ''
Could you hurry on the return to the bowl?: "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n    velocity:\
  \ 2.0\nwaypoint 15:\n    velocity: 2.0\nwaypoint 16:\n    velocity: 2.0\nwaypoint 22:\n    velocity:\
  \ 2.0\nwaypoint 23:\n    velocity: 2.0\nGot it, I'll go faster on the way back."
On your journey back to the bowl, go slower.: "waypoint 8:\n    velocity: 1/2.0\nwaypoint 9:\n    velocity:\
  \ 1/2.0\nwaypoint 15:\n    velocity: 1/2.0\nwaypoint 16:\n    velocity: 1/2.0\nwaypoint 22:\n    velocity:\
  \ 1/2.0\nwaypoint 23:\n    velocity: 1/2.0\nSure, I'll slow down on the way back."
Carry the spoon back to the bowl a bit quicker.: "waypoint 8:\n    velocity: 1.4\nwaypoint 9:\n    velocity:\
  \ 1.4\nwaypoint 15:\n    velocity: 1.4\nwaypoint 16:\n    velocity: 1.4\nwaypoint 22:\n    velocity:\
  \ 1.4\nwaypoint 23:\n    velocity: 1.4\nSure, I'll move a little more quickly on the way back."
Slower at the very beginning.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nOkay,\
  \ I'll slow down at the start."
The first time you come over, take it slower.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity:\
  \ 1/2.0\nOkay, I'll take it more slowly at the start."
At the very end, go quicker.: "waypoint 22:\n    velocity: 2.0\nwaypoint 23:\n    velocity: 2.0\nGot it,\
  \ I'll move more quickly toward the end."
Right at the end, take it slower.: "waypoint 17:\n    velocity: 1/2.0\nwaypoint 18:\n    velocity: 1/2.0\n\
  waypoint 19:\n    velocity: 1/2.0\nGot it, I'll take it more slowly toward the end."
While you're putting the spoon away, move quicker.: "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n   \
  \ velocity: 2.0\nwaypoint 15:\n    velocity: 2.0\nwaypoint 16:\n    velocity: 2.0\nwaypoint 22:\n  \
  \  velocity: 2.0\nwaypoint 23:\n    velocity: 2.0\nOkay, I'll pick up the pace on the way back."
Quit prodding the spoon at my lips.: "mouth:\n    force: 1/2.0\nSure, I'll use less pressure around your\
  \ lips."
You're poking the cloth into my elbow, softer.: "left elbow:\n    force: 1/2.0\nOkay, I'll press more\
  \ lightly around your elbow."
Push the spoon on my lip a little less.: "mouth:\n    force: 1/1.4\nGot it, I'll use a little less pressure\
  \ around your lip."
Go slower and stop ramming the spoon into my lip.: "global:\n    velocity: 1/2.0\nmouth:\n    force: 1/2.0\n\
  Sure, I'll go slower and be gentler around your lip."
You're scrubbing away too hard at my elbow.: "left elbow:\n    force: 1/2.0\nI'll use less pressure around\
  \ your elbow."
Be ever so soft with my wrist.: "left wrist:\n    force: 1/2.0\nOkay, I'll be gentler around your wrist."
This is ridiculously slow.: "global:\n    velocity: 3.0\nOkay, I'll move much more quickly."
The pace is unbearably slow today.: "global:\n    velocity: 2.0\nGot it, I'll go faster."
Softer at my wrist, it's sore where I fell on it.: "left wrist:\n    force: 1/2.0\nGot it, I'll use less\
  \ pressure around your wrist."
Go harder at my elbow, the skin's dry there.: "left elbow:\n    force: 2.0\nOkay, I'll use more pressure\
  \ around your elbow."
Quicker please, the water's dripping on the floor.: "global:\n    velocity: 2.0\nI'll go faster."
Still too much, lower it again.: "global:\n    force: 1/2.5\nI'll be even gentler."
Hmm, a bit much, ease off a touch.: "global:\n    velocity: 1/1.0954451150103321\nI'll take it just a\
  \ touch more slowly."
Too much, take it down slightly.: "global:\n    force: 1/1.1832159566199232\nSure, I'll be just a touch\
  \ gentler."
No, the other way, gentler.: "left wrist:\n    force: 1/3.0\nSure, I'll be gentler."
Gentler on my neck, please.: "nape of neck:\n    force: 1/2.0\nI'll use less pressure around your neck."
Keep a bit further from my neck.: "nape of neck:\n    attract: 1/1.4\nGot it, I'll give your neck a little\
  \ more room."
Slower over my left shoulder blade.: "left shoulder blade:\n    velocity: 1/2.0\nI'll go slower around\
  \ your left shoulder blade."
Firmer on the left shoulder, lighter on the right one.: "left shoulder blade:\n    force: 2.0\nright shoulder\
  \ blade:\n    force: 1/2.0\nI'll press more firmly around your left shoulder and be gentler around your\
  \ right shoulder blade."
Lighter on the right shoulder blade and firmer on the left.: "right shoulder blade:\n    force: 1/2.0\n\
  left shoulder blade:\n    force: 2.0\nSure, I'll use less pressure around your right shoulder blade\
  \ and use more pressure around your left shoulder blade."
When you're done and heading off, go faster.: "waypoint 9:\n    velocity: 2.0\nSure, I'll move more quickly\
  \ on the way back."
go softer on the back of my nick: "nape of neck:\n    force: 1/2.0\nSure, I'll press more lightly around\
  \ your neck."
Slower at the base of my back.: "small of back:\n    velocity: 1/2.0\nOkay, I'll go slower around your\
  \ lower back."
You're moving a bit quick down my arm.: "global:\n    velocity: 1/1.4\nI'll go a little slower."
much jen taller near my elbow: "left elbow:\n    force: 1/2.5\nSure, I'll use a lot less pressure around\
  \ your elbow."
stay a way from the plate: "plate:\n    attract: 1/2.0\nI'll keep further away from the plate."
Be careful as you pull away, no need to hurry.: "waypoint 13:\n    velocity: 1/2.0\nwaypoint 14:\n   \
  \ velocity: 1/2.0\nSure, I'll slow down on the way back."
As you come away from my arm, go faster.: "waypoint 5:\n    velocity: 2.0\nwaypoint 9:\n    velocity:\
  \ 2.0\nwaypoint 13:\n    velocity: 2.0\nwaypoint 17:\n    velocity: 2.0\nwaypoint 18:\n    velocity:\
  \ 2.0\nwaypoint 19:\n    velocity: 2.0\nI'll go faster on the way back."
Go slower at the very beginning, it startles me.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n   \
  \ velocity: 1/2.0\nGot it, I'll go slower at the start."
That doesn't sit well with me.: "global:\n    clarification: true\nWhat should I do differently?"
Gentler on my wrist, it bruises easily.: "left wrist:\n    force: 1/2.0\nI'll press more lightly around\
  \ your wrist."
Go lighter round the back of my neck.: "nape of neck:\n    force: 1/2.0\nOkay, I'll press more lightly\
  \ around your neck."
Scrub harder, the dirt isn't coming off.: "global:\n    force: 2.0\nOkay, I'll use more pressure."
Get closer to the laptop and go slower there.: "laptop:\n    attract: 2.0\n    velocity: 1/2.0\nI'll stay\
  \ closer to the laptop and go slower there."
My nurse says my skin is getting better.: ''
Mainly around the vase.: "flower vase:\n    force: 1/2.0\nSure, I'll press more lightly around the flower\
  \ vase."
Put some more soap on my arm.: ''
Lift it about 3 cm higher.: "global:\n    shift:\n        up: 0.03\nSure, I'll move up."
Only the scratching bit should be quicker.: "waypoint 3:\n    velocity: 1.4\nwaypoint 4:\n    velocity:\
  \ 1.4\nwaypoint 5:\n    velocity: 1.4\nwaypoint 6:\n    velocity: 1.4\nwaypoint 7:\n    velocity: 1.4\n\
  waypoint 8:\n    velocity: 1.4\nwaypoint 9:\n    velocity: 1.4\nwaypoint 10:\n    velocity: 1.4\nwaypoint\
  \ 11:\n    velocity: 1.4\nwaypoint 12:\n    velocity: 1.4\nSure, I'll go a little faster while I'm working."
Ease off once you get over to my elbow.: "left elbow:\n    force: 1/2.0\nGot it, I'll be gentler around\
  \ your elbow."
Keep off the bony part of my wrist.: "left wrist:\n    attract: 1/2.0\nGot it, I'll give your wrist more\
  \ room."
