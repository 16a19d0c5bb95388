# gold replies for cases/heldout3 (utterance -> raw reply, paper wire format)
Could you go a touch quicker overall?: "global:\n    velocity: 1.3\nI'm going a little quicker."
Goodness, you're crawling along. Speed it up.: "global:\n    velocity: 2.0\nI'm speeding up."
Go at half the speed, if you would be so kind.: "global:\n    velocity: 1/2.0\nI'm going at half the speed."
Ease up on the speed around the elbow.: "left elbow:\n    velocity: 1/2.0\nI'll move more slowly around your elbow."
Faster, please.: "global:\n    velocity: 2.0\nI'm scratching faster."
Just a tad slower for me.: "global:\n    velocity: 1/1.25\nI'm slowing down slightly."
Three times as fast as this.: "global:\n    velocity: 3.0\nI'm going three times as fast."
You can hurry up a fair bit, I'm hungry.: "global:\n    velocity: 2.0\nI'm moving faster."
Slow it right down as you get near my mouth.: "mouth:\n    velocity: 1/2.5\nI'll move much more slowly near your mouth."
Much, much slower.: "global:\n    velocity: 1/3.0\nI'm going much more slowly."
Pick up the pace a little at my wrist.: "right wrist:\n    velocity: 1.4\nI'll go a little faster at your wrist."
Scrub a bit harder, I won't break.: "global:\n    force: 1.5\nI'm pressing a bit harder."
Lighter touch, please.: "global:\n    force: 1/2.0\nI'm using a lighter touch."
Press more firmly on the wrist.: "left wrist:\n    force: 2.0\nI'll press more firmly on your wrist."
My elbow is tender, don't press so hard there.: "left elbow:\n    force: 1/2.0\nI'll be gentler around your elbow."
Harder. I can barely feel it.: "global:\n    force: 2.0\nI'm scratching harder."
Give it double the pressure.: "global:\n    force: 2.0\nI'm doubling the pressure."
Ouch, that's way too hard.: "global:\n    force: 1/3.0\nI'm pressing much more lightly."
Slightly less pressure would be nice.: "global:\n    force: 1/1.25\nI'm easing the pressure slightly."
Don't push the spoon so hard against my lips.: "mouth:\n    force: 1/2.0\nI'll press more gently against your lips."
Softer, dear.: "global:\n    force: 1/2.0\nI'm using less pressure."
Could you scratch a bit further up my arm?: "left elbow:\n    attract: 1.5\nI'll scratch a bit further up your arm."
Move over toward my elbow.: "left elbow:\n    attract: 2.0\nI'm moving toward your elbow."
Keep your distance from my wrist, it's sore.: "left wrist:\n    attract: 1/2.0\nI'll stay farther from your wrist."
Bring the spoon in closer to my mouth, I can't reach it.: "mouth:\n    attract: 2.0\nI'll bring the spoon closer to your mouth."
You're coming too close to my face, back off a little.: "mouth:\n    attract: 1/1.5\nI'll stay a little farther from your\
  \ face."
Stay closer to my elbow when you get there.: "left elbow:\n    attract: 2.0\nI'll stay closer to your elbow."
Not so close to the elbow.: "right elbow:\n    attract: 1/2.0\nI'll keep farther from your elbow."
On your way over to me at the start, you can go quicker.: "waypoint 1:\n    velocity: 2.0\nwaypoint 2:\n    velocity: 2.0\n\
  I'll come over to you faster."
When you leave at the end, slowly please.: "waypoint 17:\n    velocity: 1/2.0\nwaypoint 18:\n    velocity: 1/2.0\nwaypoint\
  \ 19:\n    velocity: 1/2.0\nI'll leave more slowly at the end."
Come in slower before you touch me.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll approach more\
  \ slowly."
Once you're finished scratching, pull away faster.: "waypoint 13:\n    velocity: 2.0\nwaypoint 14:\n    velocity: 2.0\nI'll\
  \ move away faster when I'm done."
Coming toward me the first time, a good deal slower.: "waypoint 1:\n    velocity: 1/2.5\nwaypoint 2:\n    velocity: 1/2.5\n\
  I'll come toward you much more slowly."
After the last bite, head back quicker.: "waypoint 22:\n    velocity: 2.0\nwaypoint 23:\n    velocity: 2.0\nI'll head back\
  \ faster after the last bite."
Going back home at the very end, a little brisker.: "waypoint 17:\n    velocity: 1.4\nwaypoint 18:\n    velocity: 1.4\nwaypoint\
  \ 19:\n    velocity: 1.4\nI'll head home a little faster at the end."
Slower and gentler, please.: "global:\n    velocity: 1/2.0\n    force: 1/2.0\nI'm slowing down and using less pressure."
Go faster overall, but softer on my elbow.: "global:\n    velocity: 2.0\nleft elbow:\n    force: 1/2.0\nI'm going faster and\
  \ pressing more gently on your elbow."
A little harder and a little slower.: "global:\n    velocity: 1/1.3\n    force: 1.3\nI'm pressing a little harder and going\
  \ a little slower."
Slow down and come closer to my mouth.: "global:\n    velocity: 1/2.0\nmouth:\n    attract: 2.0\nI'm slowing down and coming\
  \ closer to your mouth."
Firmer on the wrist and lighter on the elbow.: "left wrist:\n    force: 2.0\nleft elbow:\n    force: 1/2.0\nI'll press harder\
  \ on your wrist and lighter on your elbow."
Quicker and with more oomph.: "global:\n    velocity: 2.0\n    force: 2.0\nI'm going faster and pressing harder."
Take it slower and don't get so close to my elbow.: "global:\n    velocity: 1/2.0\nright elbow:\n    attract: 1/2.0\nI'm slowing\
  \ down and keeping farther from your elbow."
A tiny bit more.: "global:\n    velocity: 1.3\nI'm going a little faster still."
Even less than that, please.: "left wrist:\n    force: 1/2.0\nI'm pressing even more gently on your wrist."
Undo that, it was better before.: "global:\n    velocity: 2.0\nI'm going back to the speed from before."
Wrong way round, the other way.: "global:\n    velocity: 1/3.0\nI'm going slower instead."
It's pressing too hard there.: "left elbow:\n    force: 1/2.0\nI'll press more gently around your elbow."
Even closer.: "mouth:\n    attract: 2.0\nI'm coming even closer to your mouth."
Hmm, now that's too much, ease off a little.: "global:\n    force: 1/1.3\nI'm easing off the pressure a little."
Never mind what I said a moment ago.: "left wrist:\n    velocity: 2.0\nI'm going back to the usual speed at your wrist."
You're going way too fast.: "global:\n    velocity: 1/3.0\nI'm slowing down a lot."
Still a bit quick.: "global:\n    velocity: 1/1.3\nI'm slowing down a little more."
Just slow down around it.: "left wrist:\n    velocity: 1/2.0\nI'll move more slowly around your wrist."
Can you go fast or please.: "global:\n    velocity: 2.0\nI'm going faster."
Be more jen tell with me.: "global:\n    force: 1/2.0\nI'm being gentler."
Press harder on my risk.: "left wrist:\n    force: 2.0\nI'm pressing harder on your wrist."
Closer to my mouse please.: "mouth:\n    attract: 2.0\nI'll come closer to your mouth."
Less pressure on the elbo.: "left elbow:\n    force: 1/2.0\nI'm using less pressure on your elbow."
Go a little slow were.: "global:\n    velocity: 1/1.3\nI'm going a little slower."
Can you move fasta.: "global:\n    velocity: 2.0\nI'm moving faster."
soft her please it's too rough: "global:\n    force: 1/2.0\nI'm scratching more softly."
Whoa, stop!: "global:\n    stop: true\nI'm stopping now."
Please stop right now.: "global:\n    stop: true\nI'm stopping right now."
No no, stop it.: "global:\n    stop: true\nI'm stopping."
Hold on, stop a moment.: "global:\n    stop: true\nI'm stopping."
Stop, that hurts!: "global:\n    stop: true\nI'm stopping right away."
I said stop.: "global:\n    stop: true\nI'm stopping."
Could you stop, please?: "global:\n    stop: true\nI'm stopping now."
Okay, stop moving.: "global:\n    stop: true\nI'm stopping."
Stop rushing me like that.: "global:\n    velocity: 1/2.0\nI'm slowing down."
Stop being so rough with me.: "global:\n    force: 1/2.0\nI'm being gentler."
Stop getting so close to my mouth.: "mouth:\n    attract: 1/2.0\nI'll stay farther from your mouth."
Don't stop, you're doing fine.: ''
Hmm, that's not quite right.: "global:\n    clarification: true\nWhat isn't quite right?"
I'm not comfortable with this.: "global:\n    clarification: true\nWhat about it is uncomfortable for you?"
Something is wrong with my wrist.: "global:\n    clarification: true\nWhat is wrong with your wrist?"
Could you try doing it some other way?: "global:\n    clarification: true\nHow would you like it to be different?"
No, not like that, dear.: "global:\n    clarification: true\nHow would you like it instead?"
That feels strange.: "global:\n    clarification: true\nWhat feels strange?"
Eh, I don't know about this.: "global:\n    clarification: true\nWhat are you unsure about?"
My granddaughter visits on Sundays.: ''
It's quite warm in here today.: ''
Mm, this applesauce is lovely.: ''
Tell the nurse I'll be ready at noon.: ''
Did you watch the match last night, Harold?: ''
I've been feeling much better this week.: ''
Make the water a bit warmer.: ''
Be gentler on my knee.: "global:\n    clarification: true\nI'm not working near your knee. What would you like me to change?"
Now do my back, it's itching terribly.: ''
Put more applesauce on the spoon.: ''
Put some music on, would you?: ''
Slow down by my ankle.: "global:\n    clarification: true\nI'm not near your ankle. What would you like me to change?"
You can wipe quicker than that.: "global:\n    velocity: 2.0\nI'm wiping faster."
Go slowly around the laptop.: "laptop:\n    velocity: 1/2.0\nI'll move slowly around the laptop."
Put some elbow grease into it.: "global:\n    force: 2.0\nI'm pressing harder."
Press gently near the plate, it's my good china.: "plate:\n    force: 1/2.0\nI'll be gentle near the plate."
Keep well away from the vase.: "flower vase:\n    attract: 1/2.5\nI'll keep well away from the vase."
Get a bit closer to the mug, there's a ring there.: "coffee mug:\n    attract: 1.5\nI'll wipe a bit closer to the mug."
Shift everything two centimetres to the left.: "global:\n    shift:\n        left: 0.02\nI'm shifting over two centimetres\
  \ to the left."
Stop the wiping.: "global:\n    stop: true\nI'm stopping."
That's not how I'd do it.: "global:\n    clarification: true\nHow would you like it done?"
I bought that vase in Lisbon.: ''
Dust the windowsill too.: ''
More than that.: "global:\n    force: 1.5\nI'm pressing harder still."
Slow down overall, and press lighter by the laptop.: "global:\n    velocity: 1/2.0\nlaptop:\n    force: 1/2.0\nI'm slowing\
  \ down and pressing lighter by the laptop."
By the lap top go slow her.: "laptop:\n    velocity: 1/2.0\nI'll go slower by the laptop."
Come in to the table slowly at the start.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll come\
  \ in to the table more slowly."
Put it back where it was.: "global:\n    shift:\n        right: 0.03\nI'm moving back to where I was."
Reach a bit further forward.: "global:\n    shift:\n        forward: 0.02\nI'm reaching a bit further forward."
Stop dawdling around the mug.: "coffee mug:\n    velocity: 2.0\nI'll move faster around the mug."
Sand faster, we haven't got all day.: "global:\n    velocity: 2.0\nI'm sanding faster."
A wee bit slower on the board.: "global:\n    velocity: 1/1.25\nI'm sanding a little slower."
Lean on it harder.: "global:\n    force: 1.8\nI'm pressing harder."
Go lighter near the vise, the board flexes there.: "vise:\n    force: 1/2.0\nI'll press lighter near the vise."
Slow down passing the paint tin so you don't knock it.: "paint tin:\n    velocity: 1/2.0\nI'll slow down by the paint tin."
Stay clear of the paint tin.: "paint tin:\n    attract: 1/2.0\nI'll stay clear of the paint tin."
You're brushing the toolbox, move away from it.: "toolbox:\n    attract: 1/2.0\nI'll move away from the toolbox."
Get right up close to the vise, that end's still rough.: "vise:\n    attract: 2.5\nI'll get closer to the vise."
Move the whole path a centimetre to the left.: "global:\n    shift:\n        left: 0.01\nI'm moving one centimetre to the\
  \ left."
Bring it back toward me by two centimetres.: "global:\n    shift:\n        back: 0.02\nI'm shifting two centimetres back."
Stop the sander!: "global:\n    stop: true\nI'm stopping."
Wait, stop, there's a nail.: "global:\n    stop: true\nI'm stopping now."
That doesn't look right to me.: "global:\n    clarification: true\nWhat doesn't look right?"
My father built this bench in 1962.: ''
Switch to a finer grit.: ''
Bit less than that.: "global:\n    force: 1/1.3\nI'm easing the pressure a bit."
Scrap that last change.: "paint tin:\n    velocity: 2.0\nI'm going back to the usual speed by the paint tin."
Faster, and ease off the pressure by the toolbox.: "global:\n    velocity: 2.0\ntoolbox:\n    force: 1/2.0\nI'm going faster\
  \ and pressing less by the toolbox."
Mover way from the tool box.: "toolbox:\n    attract: 1/2.0\nI'll move away from the toolbox."
When you lift off at the end, go slower.: "waypoint 9:\n    velocity: 1/2.0\nwaypoint 10:\n    velocity: 1/2.0\nI'll lift\
  \ off more slowly at the end."
Stop bearing down so much near the vise.: "vise:\n    force: 1/2.0\nI'll press less near the vise."
Too heavy-handed.: "global:\n    force: 1/2.0\nI'm pressing more lightly."
