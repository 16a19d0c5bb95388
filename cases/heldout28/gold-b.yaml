# cases/heldout28: held-back set, never tune on it (see README.md)
Oh, that's a bit quick for me, love, can you take it slower?: "global:\n    velocity: 1/2.0\nI'm slowing down."
You can get a move on, I'm not made of glass.: "global:\n    velocity: 2.0\nI'm speeding up."
Just a touch slower, please, my legs are wobbly.: "global:\n    velocity: 1/1.25\nI'm slowing down a little."
Go slower when you're at my back, I need time to get my balance.: "lower back:\n    velocity: 1/2.0\nI'll go slower at your lower back."
You're shoving me a bit hard there.: "global:\n    force: 1/1.5\nI'm pushing a little more gently."
I need a bit more of a push to get up, I'm heavier than I look.: "global:\n    force: 1.3\nI'm pushing a little more firmly."
Go easy on my hip, it's the one they replaced.: "right hip:\n    force: 1/2.0\nI'll be gentler at your hip."
Push about twice as firmly on my lower back.: "lower back:\n    force: 2.0\nI'm pushing twice as firmly on your lower back."
Can you put your hand a bit more to the left?: "global:\n    shift:\n        left: 0.03\nI'm moving my hand a little to your left."
Don't hold me so close to my hip, it's tender.: "right hip:\n    attract: 1/2.0\nI'll keep further from your hip."
Move your hand nearer the small of my back.: "lower back:\n    attract: 2.0\nI'm moving closer to your lower back."
Could you come up a couple of inches higher? You're a bit low.: "global:\n    shift:\n        up: 0.05\nI'm moving my hand a little higher."
Take your time coming over to me, there's no rush.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll come towards you more slowly."
Once I'm up you can pull away quicker.: "waypoint 7:\n    velocity: 2.0\nwaypoint 8:\n    velocity: 2.0\nI'll move away faster afterwards."
Slow down a bit when you're leaving, I might still be wobbly.: "waypoint 7:\n    velocity: 1/1.25\nwaypoint 8:\n    velocity: 1/1.25\nI'll leave a little more slowly."
Speed up the bit where you're reaching for me, it takes ages.: "waypoint 1:\n    velocity: 2.0\nwaypoint 2:\n    velocity: 2.0\nI'll reach for you faster."
Slower and a bit gentler, please.: "global:\n    force: 1/1.25\n    velocity: 1/2.0\nI'm slowing down and pushing a little more gently."
Push harder on my lower back but go slower overall.: "global:\n    velocity: 1/2.0\nlower back:\n    force: 2.0\nI'm pushing harder on your lower back and slowing down."
Move a bit further forward and don't go so fast.: "global:\n    velocity: 1/2.0\n    shift:\n        forward: 0.03\nI'm moving a little forward and slowing down."
Be gentler round my hip and slow down there too.: "right hip:\n    force: 1/2.0\n    velocity: 1/2.0\nI'll be gentler and slower at your hip."
Slower still, dear.: "global:\n    velocity: 1/1.5\nI'm slowing down even more."
Ooh no, that's too much, put it back how it was.: "lower back:\n    force: 1/2.0\nI'm going back to the earlier pressure on your lower back."
No, no, the other way, love.: "global:\n    shift:\n        right: 0.06\nI'm moving my hand to your right instead."
Not so much pressure.: "right hip:\n    force: 1/2.0\nI'll press more gently at your hip."
can you go slow her a bit for me: "global:\n    velocity: 1/2.0\nI'm slowing down."
Less pleasure on my hip please.: "right hip:\n    force: 1/2.0\nI'll press more lightly on your hip."
move your hand a bit to the lift: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
push hard are on my lower back: "lower back:\n    force: 2.0\nI'm pushing harder on your lower back."
Stop, stop, I'm going dizzy!: "global:\n    stop: true\nI'm stopping."
Oh stop, I need to sit back down.: "global:\n    stop: true\nI'm stopping."
Stop pushing my back so hard.: "lower back:\n    force: 1/2.0\nI'll push more gently on your lower back."
Don't stop, I'm nearly up.: ''
Ooh, I don't much like that, pet.: "global:\n    clarification: true\nWhat would you like me to change?"
Something's not quite right with my hip.: "global:\n    clarification: true\nWhat would you like me to change at your hip?"
Hmm, no, not like that, dear.: "global:\n    clarification: true\nHow would you like it instead?"
That feels a bit funny at the back.: "global:\n    clarification: true\nWhat would you like me to change at your lower back?"
My daughter's coming round at four.: ''
Isn't it a lovely morning?: ''
I used to dance every Saturday night, you know.: ''
Now where did I put my glasses?: ''
Can you rub my shoulders while you're at it?: ''
Make the chair a bit higher first.: ''
Push a bit softer on my elbow.: ''
Hold my left ankle steady for me.: ''
You're winding that on too fast for me to keep up.: "global:\n    velocity: 1/2.0\nI'm slowing down."
Could you speed up a little? My leg's getting stiff.: "global:\n    velocity: 1.3\nI'm going a little faster."
That's painfully slow, go much quicker.: "global:\n    velocity: 2.5\nI'm going a lot faster."
Go a bit slower round the ankle, it's swollen.: "left ankle:\n    velocity: 1/1.3\nI'll go a little slower around your ankle."
Ooh, that's a bit tight.: "global:\n    force: 1/1.5\nI'm wrapping a little more loosely."
It needs to be snugger than that or it'll slip down.: "global:\n    force: 2.0\nI'm wrapping it more firmly."
Not so tight over the knee, please.: "left knee:\n    force: 1/2.0\nI'll wrap more loosely at your knee."
Cut the tension by about a third.: "global:\n    force: 1/1.5\nI'm reducing the pressure by a third."
Keep the bandage well away from my knee, I've a sore there.: "left knee:\n    attract: 1/2.0\nI'll keep away from your knee."
Come in closer around the ankle bone.: "left ankle:\n    attract: 2.0\nI'm moving closer to your ankle."
Start further down, right by my toes.: "left foot:\n    attract: 2.0\nI'm moving closer to your toes."
Carry it further up my leg, towards the knee.: "left knee:\n    attract: 2.0\nI'm moving further up towards your knee."
On your way in, come a bit slower so I can see you.: "waypoint 1:\n    velocity: 1/1.3\nwaypoint 2:\n    velocity: 1/1.3\nI'll approach a little more slowly."
You can whizz off faster once you're done.: "waypoint 9:\n    velocity: 2.0\nwaypoint 10:\n    velocity: 2.0\nI'll move away faster when I'm finished."
Don't rush towards my leg at the start.: "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\nI'll come towards your leg more slowly."
When you're pulling away afterwards, slow it right down.: "waypoint 9:\n    velocity: 1/2.5\nwaypoint 10:\n    velocity: 1/2.5\nI'll move away much more slowly."
Looser and slower, please.: "global:\n    force: 1/2.0\n    velocity: 1/2.0\nI'm wrapping more loosely and more slowly."
Tighter round my ankle, and you can go a bit quicker.: "global:\n    velocity: 1.3\nleft ankle:\n    force: 2.0\nI'm wrapping tighter at your ankle and going a little faster."
Ease up on the knee and keep away from it a touch.: "left knee:\n    attract: 1/1.3\n    force: 1/2.0\nI'll be looser at your knee and keep a little further from it."
Much slower on the way in, and lighter on my foot.: "waypoint 1:\n    velocity: 1/2.5\nwaypoint 2:\n    velocity: 1/2.5\nleft foot:\n    force: 1/2.0\nI'll approach much more slowly and be lighter on your\
  \ foot."
Bit more than that, if you can.: "global:\n    velocity: 1.3\nI'm going a little faster again."
Actually, undo that, it was fine before.: "left foot:\n    force: 1/2.0\nI'm putting the pressure on your foot back as it was."
No, sorry, I meant my knee.: "left ankle:\n    force: 2.0\nleft knee:\n    force: 1/2.0\nI'll loosen it at your knee instead."
It's too tight there.: "left ankle:\n    force: 1/2.0\nI'll wrap more loosely at your ankle."
its two tight loosen it off a bit: "global:\n    force: 1/1.5\nI'm loosening it a little."
slow down around my uncle: "left ankle:\n    velocity: 1/2.0\nI'll slow down around your ankle."
you can go fast or now I'm settled: "global:\n    velocity: 2.0\nI'm going faster."
gentler on my need please: "left knee:\n    force: 1/2.0\nI'll be gentler at your knee."
Stop, that's pinching!: "global:\n    stop: true\nI'm stopping."
Can you stop please, I need the loo.: "global:\n    stop: true\nI'm stopping."
Stop going so near my knee.: "left knee:\n    attract: 1/2.0\nI'll keep further from your knee."
Stop wrapping it so tight round my foot.: "left foot:\n    force: 1/2.0\nI'll wrap more loosely around your foot."
That's not very comfy.: "global:\n    clarification: true\nWhat would you like me to change?"
Something's off with my knee now.: "global:\n    clarification: true\nWhat would you like me to change at your knee?"
Oh dear, I'm not sure about this.: "global:\n    clarification: true\nWhat would you like me to do differently?"
It feels odd round the ankle.: "global:\n    clarification: true\nWhat would you like me to change at your ankle?"
My sister had one of these on after her operation.: ''
Was that the doorbell just now?: ''
They said on the radio it'd rain later.: ''
Thank you, you're ever so good.: ''
Could you do my right leg as well after?: ''
Make the bandage a bit warmer.: ''
Can you check my blood pressure while you're there?: ''
Mind my hip while you're doing that.: ''
