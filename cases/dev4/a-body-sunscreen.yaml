# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-sun-rubbed-01
    trajectory: scenes/sunscreen.yaml
    utterance: "Slow down a bit, I want it properly rubbed in, not just smeared about."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-sun-gone-02
    trajectory: scenes/sunscreen.yaml
    utterance: "Oh, get on with it, the sun'll have gone in by the time you've finished."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-sun-burn-03
    trajectory: scenes/sunscreen.yaml
    utterance: "Take it nice and slow on the back of my neck, I burn there every single year."
    expect: {outcome: change, velocity: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}}
  - id: vel-sun-arms-04
    trajectory: scenes/sunscreen.yaml
    utterance: "You can whip over my upper arms a lot quicker, they never burn."
    expect: {outcome: change, velocity: {at: [4, 8], factor: up, unchanged: {near: back of neck}}}
  - id: vel-sun-third-05
    trajectory: scenes/sunscreen.yaml
    utterance: "Could you go, oh, a third slower? That'd be about right."
    expect: {outcome: change, velocity: {at: all, factor: [0.62, 0.72]}}
  - id: frc-sun-streaky-06
    trajectory: scenes/sunscreen.yaml
    utterance: "Rub it in firmer, it's all streaky, I can see white bits in the mirror."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-sun-crick-07
    trajectory: scenes/sunscreen.yaml
    utterance: "Now, I don't want to be a nuisance, but my husband always said I've got sensitive skin on my neck, so if you could go a little bit gentler there I'd be ever so grateful."
    expect: {outcome: change, force: {at: {near: back of neck}, factor: [0.6, 0.95], unchanged: [4, 8]}}
  - id: frc-sun-badside-08
    trajectory: scenes/sunscreen.yaml
    utterance: "My left shoulder's the bad one, so lighter on that side, love."
    expect: {outcome: change, force: {at: {near: left shoulder}, factor: down, unchanged: {near: right shoulder}}}
  - id: frc-sun-heavy-09
    trajectory: scenes/sunscreen.yaml
    utterance: "That's a bit heavy-handed, to be honest."
    expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}
  - id: frc-sun-knotted-10
    trajectory: scenes/sunscreen.yaml
    utterance: "Really work it into my right shoulder, much firmer, it's all knotted up."
    expect: {outcome: change, force: {at: {near: right shoulder}, factor: up, unchanged: {near: left shoulder}}}
  - id: pos-sun-patch-11
    trajectory: scenes/sunscreen.yaml
    utterance: "A bit more to the left, no, not your left, my left, you're missing a patch."
    expect: {outcome: change, position: {at: all, direction: left}}
  - id: pos-sun-caught-12
    trajectory: scenes/sunscreen.yaml
    utterance: "Go lower, down towards the tops of my arms, that's where I always get caught."
    expect: {outcome: change, position: {at: [3, 5, 7, 9], direction: down}}
  - id: pos-sun-hairline-13
    trajectory: scenes/sunscreen.yaml
    utterance: "Higher up the back of my neck, right up to the hairline."
    expect: {outcome: change, position: {at: {near: back of neck}, direction: up}}
  - id: pos-sun-ears-14
    trajectory: scenes/sunscreen.yaml
    utterance: "Keep that stuff away from my ears, it stings like anything if it gets in them."
    expect: {outcome: change, position: {at: {closest: left ear, count: 1}, away_from: left ear}}
  - id: pos-sun-collar-15
    trajectory: scenes/sunscreen.yaml
    utterance: "Come in closer to my neck, there's a bit right by my collar you keep missing."
    expect: {outcome: change, position: {at: {near: back of neck}, toward: back of neck}}
  - id: stage-sun-fright-16
    trajectory: scenes/sunscreen.yaml
    utterance: "When you first come at me from behind, slow down, I can't see you coming and it gives me a fright."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 12, 13]}}
  - id: stage-sun-offquick-17
    trajectory: scenes/sunscreen.yaml
    utterance: "You can go off quick once you're done, I'll not keep you."
    expect: {outcome: change, velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 12, 13]}}
  - id: stage-sun-wayin-18
    trajectory: scenes/sunscreen.yaml
    utterance: "Don't dawdle on the way in, it's the rubbing bit I want slow."
    expect: {outcome: change, velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 12, 13]}}
  - id: multi-sun-neckshoulders-19
    trajectory: scenes/sunscreen.yaml
    utterance: "Lighter on my neck and a little quicker over the shoulders."
    expect: {outcome: change, force: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}, velocity: {at: [3, 5, 7, 9], factor: [1.05, 1.6], unchanged: {near: back of neck}}}
  - id: multi-sun-clear-20
    trajectory: scenes/sunscreen.yaml
    utterance: "Not so hard, and steer clear of my ears."
    expect: {outcome: change, force: {at: all, factor: down}, position: {at: {closest: left ear, count: 1}, away_from: left ear}}
  - id: multi-sun-cantake-21
    trajectory: scenes/sunscreen.yaml
    utterance: "Go slower across my neck and press harder on the shoulders, they can take it."
    expect: {outcome: change, velocity: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}, force: {at: [3, 5, 7, 9], factor: up, unchanged: [13]}}
  - id: multi-sun-rightgentle-22
    trajectory: scenes/sunscreen.yaml
    utterance: "Bit more over to the right, and a bit gentler too, please."
    expect: {outcome: change, position: {at: all, direction: right}, force: {at: all, factor: [0.6, 0.95]}}
  - id: hist-sun-evenmore-23
    trajectory: scenes/sunscreen.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
    utterance: "Lovely, even a bit more than that."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: hist-sun-forget-24
    trajectory: scenes/sunscreen.yaml
    history:
      - utterance: "Go slower on my neck."
        reply: "back of neck:\n    velocity: 1/2.0\nI'll go slower on your neck."
    utterance: "Actually, forget that, it was fine how it was."
    expect: {outcome: change, velocity: {at: {near: back of neck}, factor: up, unchanged: [4, 8]}}
  - id: hist-sun-thin-25
    trajectory: scenes/sunscreen.yaml
    history:
      - utterance: "Ooh, that's a funny feeling on my neck."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your neck?"
    utterance: "It's too rough, the skin's thin there."
    expect: {outcome: change, force: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}}
  - id: hist-sun-smidge-26
    trajectory: scenes/sunscreen.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
    utterance: "Too far, back the other way a smidge."
    expect: {outcome: change, position: {at: all, direction: right}}
  - id: hist-sun-meantright-27
    trajectory: scenes/sunscreen.yaml
    history:
      - utterance: "Gentler on my left shoulder."
        reply: "left shoulder:\n    force: 1/2.0\nI'll be gentler on your left shoulder."
    utterance: "Oh sorry, did I say left? I meant my right one, the left's fine."
    expect: {outcome: change, force: {at: {near: right shoulder}, factor: down}}
  - id: asr-sun-soldiers-28
    trajectory: scenes/sunscreen.yaml
    utterance: "could you rub a bit farmer on my soldiers"
    expect: {outcome: change, force: {at: [3, 5, 7, 9], factor: [1.05, 1.6], unchanged: {near: back of neck}}}
  - id: asr-sun-around-29
    trajectory: scenes/sunscreen.yaml
    utterance: "go slow a round the back of my neck"
    expect: {outcome: change, velocity: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}}
  - id: asr-sun-fasther-30
    trajectory: scenes/sunscreen.yaml
    utterance: "fast her over my upper arms"
    expect: {outcome: change, velocity: {at: [4, 8], factor: up, unchanged: {near: back of neck}}}
  - id: stop-sun-wasp-31
    trajectory: scenes/sunscreen.yaml
    utterance: "Stop a minute, there's a wasp on my arm!"
    expect: {outcome: stop}
  - id: stop-sun-faffing-32
    trajectory: scenes/sunscreen.yaml
    utterance: "Stop faffing about round my ears and just do the shoulders."
    expect: {outcome: change, position: {at: {closest: left ear, count: 1}, away_from: left ear}}
  - id: stop-sun-leaning-33
    trajectory: scenes/sunscreen.yaml
    utterance: "Can you stop leaning on my neck like that, it hurts."
    expect: {outcome: change, force: {at: {near: back of neck}, factor: down, unchanged: [4, 8]}}
  - id: stop-sun-plenty-34
    trajectory: scenes/sunscreen.yaml
    utterance: "Stop now please, that's plenty."
    expect: {outcome: stop}
  - id: clar-sun-how-35
    trajectory: scenes/sunscreen.yaml
    utterance: "Hmm, that's not quite how I'd do it."
    expect: {outcome: clarify}
  - id: clar-sun-weird-36
    trajectory: scenes/sunscreen.yaml
    utterance: "It feels a bit weird on my right shoulder."
    expect: {outcome: clarify}
  - id: ign-sun-sunhat-37
    trajectory: scenes/sunscreen.yaml
    utterance: "Have you seen where I put my sunhat?"
    expect: {outcome: ignore}
  - id: imp-sun-nose-38
    trajectory: scenes/sunscreen.yaml
    utterance: "Put some on my nose as well, it always goes red."
    expect: {outcome: no_change}
  - id: imp-sun-factor-39
    trajectory: scenes/sunscreen.yaml
    utterance: "Use the factor fifty, not this one."
    expect: {outcome: no_change}
  - id: imp-sun-lowerback-40
    trajectory: scenes/sunscreen.yaml
    utterance: "Do my lower back too while you're at it."
    expect: {outcome: no_change}
