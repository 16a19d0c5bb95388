# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Whoa, whoa, slow down a minute, you're going at it like a bull at a gate and my feet aren't what they were."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Can we get a shift on? The taxi's due in ten minutes and I've still got my shoes to do."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Take the heel nice and steady, there's a blister on it the district nurse is keeping an eye on."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: vel-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Maybe just a smidge quicker?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "You could easily go three times as fast as this, it's only a sock, not brain surgery."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.4, 3.05]}
  - id: vel-sock-06
    trajectory: scenes/sock-on.yaml
    utterance: "Getting it over my toes is the slow part, you can hurry that bit along."
    expect:
      outcome: change
      velocity: {at: {near: left toes}, factor: up, unchanged: {near: left shin}}
  - id: vel-sock-07
    trajectory: scenes/sock-on.yaml
    utterance: "Much slower once you're up past my ankle bone, the skin on my shin tears like tissue paper."
    expect:
      outcome: change
      velocity: {at: {near: left shin}, factor: [0.33, 0.6], unchanged: {near: left toes}}
  - id: frc-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Ow, that's pulling on my toes, go easier on them."
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: {near: left shin}}
  - id: frc-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "You'll need to give it a proper tug to get it over the heel, these are the compression ones."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: up, unchanged: {near: left toes}}
  - id: frc-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "That's a bit rough, all told."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Firmer, it's just bunching up in a heap."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "Half the force round my ankle, please, it's come up like a balloon today."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: [0.45, 0.6], unchanged: {near: left toes}}
  - id: frc-sock-06
    trajectory: scenes/sock-on.yaml
    utterance: "The top of my foot's alright, you can press a little more there."
    expect:
      outcome: change
      force: {at: {near: top of the left foot}, factor: [1.03, 1.6]}
  - id: pos-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Pull it up a bit higher up my leg, it's sitting too low."
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left knee}
  - id: pos-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Don't come so close to my knee when you let go, that's the bad one."
    expect:
      outcome: change
      position: {at: [11], away_from: left knee}
  - id: pos-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Keep it off the ball of my foot if you can, I've a corn there that's murder."
    expect:
      outcome: change
      position: {at: {near: ball of the left foot}, away_from: ball of the left foot}
  - id: pos-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "You're not getting it right down round the back of the heel, go a bit lower there."
    expect:
      outcome: change
      position: {at: {near: left heel}, toward: left heel}
  - id: pos-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "Come down a bit, you're up on my shin and I want it just over the ankle bone."
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left ankle}
  - id: pos-sock-06
    trajectory: scenes/sock-on.yaml
    utterance: "Could you keep a bit closer to the top of my foot as you slide along? It's flapping about."
    expect:
      outcome: change
      position: {at: {near: top of the left foot}, toward: top of the left foot}
  - id: stage-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "You can come at my foot quicker than that to start off with."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Once you've let go, off you pop, there's no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [11, 12], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Slow down on the way in, you made me jump out of my skin."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Backing off afterwards is a bit quick for my liking."
    expect:
      outcome: change
      velocity: {at: [11, 12], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "The middle part's grand, it's just the bit where you're coming towards me that's too fast."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: multi-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Slower and gentler going over the heel, it's very tender just there."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
      force: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: multi-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Faster, but not so rough with it, eh."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: multi-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Ease off the pressure on my toes and get a move on, will you."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left toes}, factor: down, unchanged: {near: left shin}}
  - id: multi-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Go a little quicker and pull it further up my shin."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: left shin}, toward: left knee}
  - id: multi-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "Lighter on the ankle, and slower on your way out."
    expect:
      outcome: change
      velocity: {at: [11, 12], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
      force: {at: {near: left ankle}, factor: down, unchanged: {near: left toes}}
  - id: hist-sock-01
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "Slow down a little."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A wee bit more again, if you would."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-sock-02
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "Press harder over the heel."
        reply: "left heel:\n    force: 2.0\nI'm pressing harder over your heel."
    utterance: "Woah, no, that's far too much, go back to how it was."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: hist-sock-03
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's digging in at the top, round my shin."
    expect:
      outcome: change
      force: {at: {near: left shin}, factor: down, unchanged: {near: left toes}}
  - id: hist-sock-04
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "Stay away from my ankle."
        reply: "left ankle:\n    attract: 1/2.0\nI'll keep away from your ankle."
    utterance: "No, not my ankle, it's my heel I meant."
    expect:
      outcome: change
      position: {at: {near: left heel}, away_from: left heel}
  - id: hist-sock-05
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Hang on, that's a bit hair-raising, can you put it back to the speed it was?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: hist-sock-06
    trajectory: scenes/sock-on.yaml
    history:
      - utterance: "Slower around my toes."
        reply: "left toes:\n    velocity: 1/2.0\nI'm slowing down around your toes."
    utterance: "And the same for the heel while you're about it."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: asr-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "could you be gentler on my heal please"
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: asr-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "slow down by my left uncle it's swollen"
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: down, unchanged: {near: left toes}}
  - id: asr-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "fast her please were running late"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "pull it up hire up my leg"
    expect:
      outcome: change
      position: {at: {near: left shin}, toward: left knee}
  - id: asr-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "press less on my toast"
    expect:
      outcome: change
      force: {at: {near: left toes}, factor: down, unchanged: {near: left shin}}
  - id: asr-sock-06
    trajectory: scenes/sock-on.yaml
    utterance: "a little bit slow were if you don't mind"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: stop-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Stop! My toenail's caught on it."
    expect:
      outcome: stop
  - id: stop-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Okay, you can stop please, I'll manage the rest myself."
    expect:
      outcome: stop
  - id: stop-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "stop stop stop hang on"
    expect:
      outcome: stop
  - id: stop-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Stop yanking it over my heel like that."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: left toes}}
  - id: stop-sock-05
    trajectory: scenes/sock-on.yaml
    utterance: "Don't stop halfway like last time, take it right up onto my shin."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left shin}
  - id: stop-sock-06
    trajectory: scenes/sock-on.yaml
    utterance: "It keeps sort of stopping and starting, can't it just go smoothly?"
    expect:
      outcome: clarify
  - id: clar-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Ugh, no, that's all wrong somehow."
    expect:
      outcome: clarify
  - id: clar-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "My heel feels funny when you do that."
    expect:
      outcome: clarify
  - id: clar-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Hmm, can you do it the way my carer Janet does it?"
    expect:
      outcome: clarify
  - id: clar-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "No, no, not like that, dear, not like that at all."
    expect:
      outcome: clarify
  - id: ign-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "These are the ones my sister knitted me for Christmas, aren't they lovely?"
    expect:
      outcome: no_change
  - id: ign-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Is it raining out? I'll want my wellies if it is."
    expect:
      outcome: no_change
  - id: ign-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Dad, which shoes are you wearing today, the brown ones or the slippers?"
    expect:
      outcome: ignore
  - id: imp-sock-01
    trajectory: scenes/sock-on.yaml
    utterance: "Can you do the other sock on my right foot too when you're done?"
    expect:
      outcome: no_change
  - id: imp-sock-02
    trajectory: scenes/sock-on.yaml
    utterance: "Cut my toenails while you're down there, would you?"
    expect:
      outcome: no_change
  - id: imp-sock-03
    trajectory: scenes/sock-on.yaml
    utterance: "Can you make the sock a bit looser round the top?"
    expect:
      outcome: no_change
  - id: imp-sock-04
    trajectory: scenes/sock-on.yaml
    utterance: "Mind my right ankle, that's the one I sprained."
    expect:
      outcome: no_change
