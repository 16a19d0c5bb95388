# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
  - id: vel-sdry-rushing-01
    trajectory: scenes/side-drying.yaml
    utterance: "Goodness, you're rushing me, slow down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-sdry-chilly-02
    trajectory: scenes/side-drying.yaml
    utterance: "You can get a move on, I'm getting chilly standing here."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-sdry-smidge-03
    trajectory: scenes/side-drying.yaml
    utterance: "Just a smidge quicker, if you would."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-sdry-ribs-04
    trajectory: scenes/side-drying.yaml
    utterance: "Go slower over my ribs, they've been tender since the fall."
    expect:
      outcome: change
      velocity: {at: {near: right ribs}, factor: down, unchanged: {near: right armpit}}
  - id: vel-sdry-third-05
    trajectory: scenes/side-drying.yaml
    utterance: "Could you do it about a third faster than that?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.42]}
  - id: frc-sdry-wontbreak-01
    trajectory: scenes/side-drying.yaml
    utterance: "You can pat a bit firmer than that, I won't break."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-sdry-nothard-02
    trajectory: scenes/side-drying.yaml
    utterance: "Ooh, not so hard, dear."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-sdry-hip-03
    trajectory: scenes/side-drying.yaml
    utterance: "Lighter on my hip, that's the one they replaced."
    expect:
      outcome: change
      force: {at: {near: right hip}, factor: down, unchanged: {near: right armpit}}
  - id: frc-sdry-carer-04
    trajectory: scenes/side-drying.yaml
    utterance: "Press a good deal harder, she can hardly feel the towel."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-sdry-underarm-05
    trajectory: scenes/side-drying.yaml
    utterance: "Under my arm you could press in a little more, it's not getting dry."
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: [1.05, 1.6], unchanged: {near: right hip}}
  - id: pos-sdry-front-01
    trajectory: scenes/side-drying.yaml
    utterance: "Come round more to the front of my side, you're missing a strip."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10], direction: forward}
  - id: pos-sdry-inch-02
    trajectory: scenes/side-drying.yaml
    utterance: "Drop it down an inch or so, you're up too high on me."
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: pos-sdry-hipbone-03
    trajectory: scenes/side-drying.yaml
    utterance: "Keep off my hip bone, it's still bruised from the fall."
    expect:
      outcome: change
      position: {at: {near: right hip}, away_from: right hip}
  - id: pos-sdry-damp-04
    trajectory: scenes/side-drying.yaml
    utterance: "Get right in to my armpit, it's still damp in there."
    expect:
      outcome: change
      position: {at: {near: right armpit}, toward: right armpit}
  - id: pos-sdry-roundback-05
    trajectory: scenes/side-drying.yaml
    utterance: "Can you work a bit further round towards my back?"
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10], direction: back}
  - id: stage-sdry-fright-01
    trajectory: scenes/side-drying.yaml
    utterance: "Come at me slower to start with, you gave me a fright."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: {near: right ribs}}
  - id: stage-sdry-zipoff-02
    trajectory: scenes/side-drying.yaml
    utterance: "Once you've finished you can zip off a lot quicker."
    expect:
      outcome: change
      velocity: {at: [11, 12, 13], factor: up, unchanged: {near: right hip}}
  - id: stage-sdry-ontowel-03
    trajectory: scenes/side-drying.yaml
    utterance: "When the towel's actually on me go slower, the bits in between are fine."
    expect:
      outcome: change
      velocity: {at: [3, 4, 5, 8, 9, 10], factor: down, unchanged: [1, 12, 13]}
  - id: stage-sdry-swing-04
    trajectory: scenes/side-drying.yaml
    utterance: "Don't swing away from me so fast when you're done."
    expect:
      outcome: change
      velocity: {at: [11, 12, 13], factor: down, unchanged: {near: right ribs}}
  - id: multi-sdry-sore-01
    trajectory: scenes/side-drying.yaml
    utterance: "Slower and softer, please, I'm sore all down that side."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-sdry-ribshurry-02
    trajectory: scenes/side-drying.yaml
    utterance: "Gentler on my ribs, and you can hurry off at the end."
    expect:
      outcome: change
      force: {at: {near: right ribs}, factor: down, unchanged: {near: right armpit}}
      velocity: {at: [11, 12, 13], factor: up, unchanged: {near: right ribs}}
  - id: multi-sdry-hiparmpit-03
    trajectory: scenes/side-drying.yaml
    utterance: "Rub harder on the hip but stay out of my armpit."
    expect:
      outcome: change
      force: {at: {near: right hip}, factor: up, unchanged: {near: right armpit}}
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: multi-sdry-quickfront-04
    trajectory: scenes/side-drying.yaml
    utterance: "A touch quicker, and come more to the front as well."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: [3, 4, 5, 8, 9, 10], direction: forward}
  - id: hist-sdry-still-01
    trajectory: scenes/side-drying.yaml
    history:
      - utterance: "You're going too quick."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Still a bit quick for me, that."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-sdry-putback-02
    trajectory: scenes/side-drying.yaml
    history:
      - utterance: "Press harder on my ribs."
        reply: "right ribs:\n    force: 2.0\nI'm pressing harder on your ribs."
    utterance: "Ooh no, put it back to how you had it, that hurt."
    expect:
      outcome: change
      force: {at: {near: right ribs}, factor: down, unchanged: {near: right armpit}}
  - id: hist-sdry-otherway-03
    trajectory: scenes/side-drying.yaml
    history:
      - utterance: "Move a bit more to the front."
        reply: "global:\n    shift:\n        forward: 0.03\nI'm moving a bit to the front."
    utterance: "Oops, no, the other way."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: hist-sdry-answer-04
    trajectory: scenes/side-drying.yaml
    history:
      - utterance: "Something's not right there."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, it's far too slow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: hist-sdry-meant-05
    trajectory: scenes/side-drying.yaml
    history:
      - utterance: "Softer on my hip."
        reply: "right hip:\n    force: 1/2.0\nI'll be softer on your hip."
    utterance: "Sorry, I meant my ribs, not the hip."
    expect:
      outcome: change
      force: {at: {near: right ribs}, factor: down}
  - id: asr-sdry-jentell-01
    trajectory: scenes/side-drying.yaml
    utterance: "bit more jen tell on the rips please"
    expect:
      outcome: change
      force: {at: {near: right ribs}, factor: down, unchanged: {near: right armpit}}
  - id: asr-sdry-slowher-02
    trajectory: scenes/side-drying.yaml
    utterance: "go slow her your going to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-sdry-armbit-03
    trajectory: scenes/side-drying.yaml
    utterance: "not so close to my arm bit it tickles"
    expect:
      outcome: change
      position: {at: {near: right armpit}, away_from: right armpit}
  - id: asr-sdry-hitbone-04
    trajectory: scenes/side-drying.yaml
    utterance: "can you pat harder on my hit bone"
    expect:
      outcome: change
      force: {at: {near: right hip}, factor: up, unchanged: {near: right armpit}}
  - id: stop-sdry-sitdown-01
    trajectory: scenes/side-drying.yaml
    utterance: "Stop, stop, I need to sit down!"
    expect:
      outcome: stop
  - id: stop-sdry-faint-02
    trajectory: scenes/side-drying.yaml
    utterance: "Oh, stop it now, I feel faint."
    expect:
      outcome: stop
  - id: stop-sdry-rubbing-03
    trajectory: scenes/side-drying.yaml
    utterance: "Stop rubbing so hard under my arm."
    expect:
      outcome: change
      force: {at: {near: right armpit}, factor: down, unchanged: {near: right hip}}
  - id: stop-sdry-coughing-04
    trajectory: scenes/side-drying.yaml
    utterance: "There's no need to stop, I'm only coughing."
    expect:
      outcome: ignore
  - id: clar-sdry-whatever-01
    trajectory: scenes/side-drying.yaml
    utterance: "Oh, I didn't like that, whatever that was."
    expect:
      outcome: clarify
  - id: clar-sdry-ribs-02
    trajectory: scenes/side-drying.yaml
    utterance: "Something's off round my ribs."
    expect:
      outcome: clarify
  - id: clar-sdry-funny-03
    trajectory: scenes/side-drying.yaml
    utterance: "That's a bit funny, that is."
    expect:
      outcome: clarify
  - id: ign-sdry-husband-01
    trajectory: scenes/side-drying.yaml
    utterance: "My late husband tiled this bathroom himself, you know."
    expect:
      outcome: ignore
  - id: ign-sdry-postman-02
    trajectory: scenes/side-drying.yaml
    utterance: "Is that the postman at the door?"
    expect:
      outcome: no_change
  - id: ign-sdry-nightie-03
    trajectory: scenes/side-drying.yaml
    utterance: "Jean, can you grab her nightie off the radiator?"
    expect:
      outcome: ignore
  - id: imp-sdry-warmtowel-01
    trajectory: scenes/side-drying.yaml
    utterance: "Could you warm the towel up on the rail first?"
    expect:
      outcome: no_change
  - id: imp-sdry-leftside-02
    trajectory: scenes/side-drying.yaml
    utterance: "Do my left side as well after this one."
    expect:
      outcome: no_change
