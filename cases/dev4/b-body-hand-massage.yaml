# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you slow it down just a touch, love? It all feels a bit rushed, like you've somewhere better to be."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "You can speed it up a bit, I've got the physio coming at eleven and I'd like to be done by then."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Honestly, it's going that slowly I'm nearly nodding off in the chair here."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Take your time round my fingers, would you, they're ever so stiff with the arthritis first thing."
    expect:
      outcome: change
      velocity: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
  - id: vel-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "I reckon about half the speed you're doing now would be more like it."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-hand-06
    trajectory: scenes/hand-massage.yaml
    utterance: "Once you're up on my forearm you can whizz along a little quicker, that bit's not sore at all."
    expect:
      outcome: change
      velocity: {at: {near: right forearm}, factor: [1.03, 1.6], unchanged: {near: right fingertips}}
  - id: vel-hand-07
    trajectory: scenes/hand-massage.yaml
    utterance: "That's way too quick across the palm of my hand, I can't even feel it working."
    expect:
      outcome: change
      velocity: {at: {near: right palm}, factor: [0.33, 0.56], unchanged: [10]}
  - id: frc-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Ooh, you can dig in a lot harder than that, pet, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Not so much pressure on my thumb, that's the joint that's gone on me."
    expect:
      outcome: change
      force: {at: {near: right thumb}, factor: down, unchanged: {near: right forearm}}
  - id: frc-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "It's a touch heavy-handed, if you don't mind me saying so."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you press in properly on the forearm? I can barely feel you up there."
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: up, unchanged: {near: right fingertips}}
  - id: frc-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "Use about twenty per cent less force all over, that'd be about right I think."
    expect:
      outcome: change
      force: {at: all, factor: [0.77, 0.86]}
  - id: frc-hand-06
    trajectory: scenes/hand-massage.yaml
    utterance: "The fingertips on this right hand are awfully sensitive since the chemo, so lightly does it there."
    expect:
      outcome: change
      force: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
  - id: pos-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you shift over a little bit to my left? You're sort of riding the edge of my hand."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Keep off my thumb a bit if you can, I had it operated on in the spring."
    expect:
      outcome: change
      position: {at: {near: right thumb}, away_from: right thumb}
  - id: pos-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Work your way further up my arm, would you, more toward the elbow end."
    expect:
      outcome: change
      position: {at: {near: right forearm}, toward: inside of the right elbow}
  - id: pos-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Come in a bit closer to the middle of my palm, you keep drifting off it."
    expect:
      outcome: change
      position: {at: {near: right palm}, toward: right palm}
  - id: pos-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "A bit further forward, nearer the tips of my fingers."
    expect:
      outcome: change
      position: {at: {near: right palm}, toward: right fingertips}
  - id: pos-hand-06
    trajectory: scenes/hand-massage.yaml
    utterance: "You don't need to go so far up my arm, stay down nearer the wrist."
    expect:
      outcome: change
      position: {at: {near: right forearm}, toward: right wrist}
  - id: pos-hand-07
    trajectory: scenes/hand-massage.yaml
    utterance: "Lift up a fraction higher, you're catching the cushion underneath."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: pos-hand-08
    trajectory: scenes/hand-massage.yaml
    utterance: "You're wandering off to the right, you're halfway onto the towel now."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: stage-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "No need to creep in like that at the start, just come straight over to my hand."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: stage-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "When you lift away at the end you can go a good bit faster."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: stage-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Slow down as you're coming in to land on my fingers, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: stage-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Coming back down the arm is fine, it's the going away afterwards that's painfully slow."
    expect:
      outcome: change
      velocity: {at: [14, 15], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: stage-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you ease off the speed on the approach? It gives me a start when you swoop in like that."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: multi-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Slower, and a wee bit firmer, like a proper massage at the salon."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Take the fingers nice and slow, but on the forearm you can push a lot harder."
    expect:
      outcome: change
      velocity: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
      force: {at: {near: right forearm}, factor: [1.4, 3.0], unchanged: {near: right fingertips}}
  - id: multi-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Quicker overall, and scoot a touch to my left while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: all, direction: left}
  - id: multi-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Less pressure, and not so near my thumb, please."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: right thumb}, away_from: right thumb}
  - id: multi-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "It's all a bit much for me, can you halve the speed and halve the pressure too."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
      force: {at: all, factor: [0.45, 0.55]}
  - id: hist-hand-01
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Ooh yes, that's the spot, even more if you can manage it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-hand-02
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Slow down around my wrist."
        reply: "right wrist:\n    velocity: 1/2.0\nI'm slowing down around your wrist."
    utterance: "Actually no, put it back how it was, it felt nicer before."
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: up, unchanged: [1, 15]}
  - id: hist-hand-03
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Can you move closer to my thumb?"
        reply: "right thumb:\n    attract: 2.0\nI'm moving closer to your thumb."
    utterance: "Other way, other way! Further from it, I said."
    expect:
      outcome: change
      position: {at: {near: right thumb}, away_from: right thumb}
  - id: hist-hand-04
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Hmm, no, that's not doing it for me."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's dragging on and on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-hand-05
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Gentler on my fingertips."
        reply: "right fingertips:\n    force: 1/2.0\nI'm being gentler on your fingertips."
    utterance: "Sorry, I got muddled, I meant the forearm, not the fingers."
    expect:
      outcome: change
      force: {at: {near: right forearm}, factor: down}
  - id: hist-hand-06
    trajectory: scenes/hand-massage.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Hmm, maybe not quite that fast, somewhere in between would do."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.9]}
  - id: asr-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "can you go a bit slow or around my thumb"
    expect:
      outcome: change
      velocity: {at: {near: right thumb}, factor: down, unchanged: [9, 10]}
  - id: asr-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "press harder on the Pam of my hand"
    expect:
      outcome: change
      force: {at: {near: right palm}, factor: up, unchanged: [10]}
  - id: asr-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "can you go soft are on my finger tips"
    expect:
      outcome: change
      force: {at: {near: right fingertips}, factor: down, unchanged: {near: right forearm}}
  - id: asr-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "move a little to the lift my left"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: asr-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "slowed down by my rest"
    expect:
      outcome: change
      velocity: {at: {near: right wrist}, factor: down, unchanged: [1, 15]}
  - id: asr-hand-06
    trajectory: scenes/hand-massage.yaml
    utterance: "could you go a bit quick her its taking ages"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Stop, stop, you've caught my ring!"
    expect:
      outcome: stop
  - id: stop-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Right, please stop now, that's plenty for today, thank you."
    expect:
      outcome: stop
  - id: stop-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "ow ow ow stop it"
    expect:
      outcome: stop
  - id: stop-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Don't stop, that's absolutely lovely."
    expect:
      outcome: ignore
  - id: stop-hand-05
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you stop mashing my thumb like that?"
    expect:
      outcome: change
      force: {at: {near: right thumb}, factor: down, unchanged: [9, 10]}
  - id: stop-hand-06
    trajectory: scenes/hand-massage.yaml
    utterance: "You can stop being so careful with me, I'm not made of glass you know."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: clar-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Hmm. I don't know, that's not really how they did it at the hospital."
    expect:
      outcome: clarify
  - id: clar-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Something about my wrist isn't sitting right."
    expect:
      outcome: clarify
  - id: clar-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Oh. Well, that feels peculiar."
    expect:
      outcome: clarify
  - id: clar-hand-04
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you do it more, you know, sort of... I can't think of the word."
    expect:
      outcome: clarify
  - id: ign-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "My granddaughter painted my nails last week, look, the colour's nearly all gone now."
    expect:
      outcome: ignore
  - id: ign-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Is it nearly lunchtime, do you know? I could murder a cup of tea."
    expect:
      outcome: no_change
  - id: ign-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Margaret, could you pass me that towel when you get a sec?"
    expect:
      outcome: ignore
  - id: imp-hand-01
    trajectory: scenes/hand-massage.yaml
    utterance: "Could you do my left hand as well after this one's finished?"
    expect:
      outcome: no_change
  - id: imp-hand-02
    trajectory: scenes/hand-massage.yaml
    utterance: "Can you warm the lotion up first, it's like ice."
    expect:
      outcome: no_change
  - id: imp-hand-03
    trajectory: scenes/hand-massage.yaml
    utterance: "Give my shoulder a rub while you're there, it's been giving me gyp."
    expect:
      outcome: no_change
  - id: pos-hand-09
    trajectory: scenes/hand-massage.yaml
    utterance: "Go a bit to my left, no, sorry, my right, I always get those two muddled."
    expect:
      outcome: change
      position: {at: all, direction: right}
