# cases/heldout27: held-back set, never tune on it (see README.md)
Could you slow down a bit, love? It's all a bit quick for me.: "global:\n    velocity: 1/1.3\nI'll go a little slower."
You can speed it up, I haven't got all day.: "global:\n    velocity: 2.0\nI'm speeding up."
Take it slower round my elbow, it's a bit stiff these days.: "left elbow:\n    velocity: 1/2.0\nI'll go slower around your elbow."
You can scrub a little harder than that, I won't break.: "global:\n    force: 1.4\nI'll scrub a little harder."
Gentler on my wrist please, the skin's ever so thin there.: "left wrist:\n    force: 1/2.0\nI'll be gentler on your wrist."
I can barely feel the flannel, you know.: "global:\n    force: 2.0\nI'll press a bit firmer."
Mind my wrist, don't go so close to it, I've got a bruise there.: "left wrist:\n    attract: 1/2.0\nI'll keep further from your wrist."
You keep missing the crease of my elbow, come in closer to it.: "left elbow:\n    attract: 2.0\nI'll come closer to your elbow."
Once you're done with my arm and heading off, you can whizz back a bit quicker.: "waypoint 17:\n    velocity: 2.0\nwaypoint 18:\n    velocity: 2.0\nwaypoint 19:\n    velocity: 2.0\nI'll move away faster\
  \ when I'm done."
Come towards me more slowly at the beginning, it makes me jump.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll approach you more slowly."
Slower and a touch softer, please.: "global:\n    force: 1/1.3\n    velocity: 1/2.0\nI'll go slower and a little softer."
Go faster overall, but be gentler at my elbow.: "global:\n    velocity: 2.0\nleft elbow:\n    force: 1/2.0\nI'll go faster and be gentler at your elbow."
Keep off my wrist a bit and slow down a little while you're at it.: "global:\n    velocity: 1/1.3\nleft wrist:\n    attract: 1/1.5\nI'll keep off your wrist and slow down a little."
Still a bit much, to be honest.: "global:\n    force: 1/1.3\nI'll be a little gentler still."
Actually no, that's too slow now, put it back how it was.: "global:\n    velocity: 2.0\nI'm back to the speed from before."
Sorry, I got that wrong, I meant my elbow.: "left elbow:\n    force: 1/2.0\nleft wrist:\n    force: 2.0\nI'll be gentler at your elbow instead."
It's rubbing too hard.: "global:\n    force: 1/2.0\nI'll rub more gently."
could you go a bit jen tell her on my risk: "left wrist:\n    force: 1/1.3\nI'll be a little gentler on your wrist."
slow her down a tad please: "global:\n    velocity: 1/2.0\nI'm slowing down."
press a bit hard her on the elbow: "left elbow:\n    force: 1.3\nI'll press a little harder at your elbow."
Stop! Stop it now, I've had quite enough of that.: "global:\n    stop: true\nI'm stopping."
Can you stop scrubbing so hard, it's making my skin go red.: "global:\n    force: 1/2.0\nI'll scrub more gently."
Oh, don't stop on my account, you're doing grand.: ''
Hmm, I don't know that I care for that, dear.: "global:\n    clarification: true\nWhat would you like me to change?"
That's not right on my elbow, dear.: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
My grandson's coming round for tea on Sunday.: ''
Has anyone seen where I put my reading specs?: ''
The water's gone cold, could you warm it up for me?: ''
Give my knee a wash while you're down there.: ''
Slow down a smidge, would you?: "global:\n    velocity: 1/1.25\nI'll go a touch slower."
Quicker strokes, please, it's more satisfying that way.: "global:\n    velocity: 2.0\nI'll scratch faster."
Could you go about twice as fast?: "global:\n    velocity: 2.0\nI'm going twice as fast."
Scratch harder, I can hardly feel a thing through this sleeve.: "global:\n    force: 2.0\nI'll scratch harder."
Ow, that's way too rough.: "global:\n    force: 1/2.5\nI'll be much gentler."
Ease off the pressure by about half.: "global:\n    force: 1/2.0\nI'm halving the pressure."
The itch isn't there, it's further up my arm, sweetheart.: "left elbow:\n    attract: 2.0\nI'll move further up your arm."
Not so close to the wrist bone, please.: "left wrist:\n    attract: 1/2.0\nI'll keep away from your wrist."
You can come in a bit quicker at the start.: "waypoint 1:\n    velocity: 1.3\nwaypoint 2:\n    velocity: 1.3\nI'll come in a little quicker."
Go slower when you move your arm away from me afterwards.: "waypoint 13:\n    velocity: 1/2.0\nwaypoint 14:\n    velocity: 1/2.0\nI'll move away more slowly."
Harder and faster, please.: "global:\n    force: 2.0\n    velocity: 2.0\nI'll scratch harder and faster."
Much gentler, and a bit slower too.: "global:\n    force: 1/2.5\n    velocity: 1/1.3\nI'll be much gentler and a little slower."
Scratch higher up my arm, and a bit more slowly.: "global:\n    velocity: 1/1.3\nleft elbow:\n    attract: 2.0\nI'll move up your arm and slow down a little."
Ooh, even harder.: "global:\n    force: 1.5\nI'll press even harder."
Hmm, that's a bit too quick now, knock it back a little.: "global:\n    velocity: 1/1.3\nI'll slow down a little."
No, put it back the way it was.: "global:\n    force: 1.5\nI'm back to the pressure from before."
Higher up than that, more toward the elbow end.: "left elbow:\n    attract: 2.0\nI'll move up toward your elbow."
scratch a bit hard or: "global:\n    force: 1.3\nI'll scratch a little harder."
could you go fast or with the scratching please: "global:\n    velocity: 2.0\nI'm going faster."
bit further up the arm towards the el bow: "left elbow:\n    attract: 1.5\nI'll move a bit further up your arm."
Okay, stop now please.: "global:\n    stop: true\nI'm stopping."
Stop digging in so hard, it stings.: "global:\n    force: 1/2.0\nI'll press more gently."
Ooh, don't stop, that's exactly the spot.: ''
That's not quite doing it for me.: "global:\n    clarification: true\nWhat would you like me to change?"
Something about my wrist isn't right.: "global:\n    clarification: true\nWhat would you like me to change at your wrist?"
That nice nurse said she'd pop back around three o'clock.: ''
Lovely weather we're having, isn't it?: ''
Can you do my back next? It's driving me mad.: ''
Put some cream on it after, would you?: ''
Everything's a bit slow, can you get a move on?: "global:\n    velocity: 1.4\nI'll go a little faster."
Slow down, dear, I've still got a mouthful here.: "global:\n    velocity: 1/2.0\nI'm slowing down."
Go slower right at my mouth, I don't want it banging my teeth.: "mouth:\n    velocity: 1/2.0\nI'll go slower near your mouth."
Dig the spoon in a bit firmer when you scoop, you're not getting much.: "bowl:\n    force: 1.4\nI'll scoop a little firmer."
You're pushing the spoon into my lips awfully hard.: "mouth:\n    force: 1/2.0\nI'll be gentler at your mouth."
Lighter touch overall, please.: "global:\n    force: 1/2.0\nI'll use a lighter touch."
Bring the spoon a little closer to my mouth, I can't quite reach.: "mouth:\n    attract: 1.5\nI'll bring the spoon a little closer."
Don't shove it right up to my mouth, give me some room.: "mouth:\n    attract: 1/2.0\nI'll stay further from your mouth."
Hold the spoon a bit higher, I'm sitting up straight now.: "global:\n    shift:\n        up: 0.03\nI'll hold the spoon a bit higher."
Slower on the way to my mouth, it wobbles.: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\nwaypoint 12:\n    velocity: 1/2.0\nwaypoint 13:\n    velocity: 1/2.0\nwaypoint 19:\n    velocity:\
  \ 1/2.0\nwaypoint 20:\n    velocity: 1/2.0\nI'll go slower on the way to your mouth."
You can go back to the bowl faster, no need to dawdle.: "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n    velocity: 2.0\nwaypoint 15:\n    velocity: 2.0\nwaypoint 16:\n    velocity: 2.0\nwaypoint 22:\n\
  \    velocity: 2.0\nI'll go back to the bowl faster."
Slower and gentler near my mouth, please.: "mouth:\n    force: 1/2.0\n    velocity: 1/2.0\nI'll be slower and gentler near your mouth."
Scoop harder in the bowl, and speed up a bit overall.: "global:\n    velocity: 1.3\nbowl:\n    force: 2.0\nI'll scoop harder and go a little faster."
Just a touch more than that, if you would.: "mouth:\n    attract: 1.3\nI'll come a little closer still."
No no, I meant the other way round.: "global:\n    shift:\n        down: 0.06\nI'll hold the spoon lower instead."
Oh, undo that, it's too fast.: "global:\n    velocity: 1/2.5\nI'm back to the speed from before."
Well, it's coming at me too quickly.: "global:\n    velocity: 1/2.0\nI'll slow down."
can you come a bit closer to my mouse please I can't reach: "mouth:\n    attract: 1.5\nI'll come a little closer to your mouth."
slow down nia my mouth: "mouth:\n    velocity: 1/2.0\nI'll slow down near your mouth."
less fours on the spoon: "global:\n    force: 1/2.0\nI'll use less force."
Please stop, I've had enough for now.: "global:\n    stop: true\nI'm stopping."
Stop a moment, I need to cough.: "global:\n    stop: true\nI'm stopping."
Stop bringing it so close to my mouth.: "mouth:\n    attract: 1/2.0\nI'll keep the spoon further from your mouth."
Mm, no, not quite like that either.: "global:\n    clarification: true\nWhat would you like me to change?"
It feels a bit odd around my mouth.: "global:\n    clarification: true\nWhat would you like me to change near your mouth?"
Mm, this apple sauce is nice.: ''
What's on the telly tonight?: ''
Could you give me some soup instead of this?: ''
Wipe my chin with a napkin, would you?: ''
