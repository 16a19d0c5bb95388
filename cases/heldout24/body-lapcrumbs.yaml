# cases/heldout24: held-back set, never tune on it (see README.md)
cases:
  - id: vel-lap-toofast-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Whoa, steady on, you're going a bit quick for me, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-lap-speedup-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You can speed up, I won't break."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-lap-muchslower-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Much, much slower please, it's making me nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-lap-touch-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Could you pick up the pace just a touch?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-lap-percent-05
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Knock about twenty percent off your speed, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.77, 0.86]}
  - id: frc-lap-firmer-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You're barely touching me, you could brush a little firmer."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-lap-tummy-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Go easy on her tummy, she's only just eaten."
    expect:
      outcome: change
      force: {at: {near: tummy}, factor: down, unchanged: {near: chest}}
  - id: frc-lap-chest-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "That's a bit heavy on my chest."
    expect:
      outcome: change
      force: {at: {near: chest}, factor: down, unchanged: {near: tummy}}
  - id: frc-lap-knees-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You can do my knees a little harder, there's still bits stuck on them."
    expect:
      outcome: change
      force: {at: [7, 10], factor: [1.05, 1.6], unchanged: {near: chest}}
  - id: pos-lap-left-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You're missing a bit, shift over a little to my left."
    expect:
      outcome: change
      position: {at: [3, 4, 6, 7, 9, 10], direction: left}
  - id: pos-lap-forward-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Go a bit further forward along my lap."
    expect:
      outcome: change
      position: {at: [6, 7, 9, 10], direction: forward}
  - id: pos-lap-chest-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Come in closer on my chest, you're only skimming my shirt."
    expect:
      outcome: change
      position: {at: {near: chest}, toward: chest}
  - id: pos-lap-tummy-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Not so close to my tummy, please, it's a bit tender there."
    expect:
      outcome: change
      position: {at: {near: tummy}, away_from: tummy}
  - id: pos-lap-higher-05
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You keep missing round my collar, brush a bit higher."
    expect:
      outcome: change
      position: {at: [3, 4], direction: up}
  - id: stage-lap-approach-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Take it slower as you come towards me, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-lap-retreat-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Once you've finished you can whizz off a lot quicker."
    expect:
      outcome: change
      velocity: {at: [11, 12, 13], factor: [1.8, 3.0], unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-lap-approach-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "You can come over a bit quicker at the start, it's only the brushing I want slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [1.05, 1.6], unchanged: [3, 4, 6, 7, 9, 10]}
  - id: stage-lap-retreat-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Ease up on the speed when you pull away afterwards."
    expect:
      outcome: change
      velocity: {at: [11, 12, 13], factor: down, unchanged: [3, 4, 6, 7, 9, 10]}
  - id: multi-lap-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Slower, and a bit gentler, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-lap-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Quicker on the way in, but lighter on my knees."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 6, 7, 9, 10]}
      force: {at: [7, 10], factor: down, unchanged: {near: chest}}
  - id: multi-lap-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Move a touch to the left and press a little harder."
    expect:
      outcome: change
      position: {at: [3, 4, 6, 7, 9, 10], direction: left}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-lap-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Speed up, and don't go so close to my tummy."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: tummy}, away_from: tummy}
  - id: hist-lap-more-01
    trajectory: scenes/lap-crumbs.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A wee bit more."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-lap-undo-02
    trajectory: scenes/lap-crumbs.yaml
    history:
      - utterance: "Press harder on my chest."
        reply: "chest:\n    force: 2.0\nI'm pressing harder on your chest."
    utterance: "No, put it back how it was, that's too much."
    expect:
      outcome: change
      force: {at: {near: chest}, factor: [0.4, 0.6], unchanged: {near: tummy}}
  - id: hist-lap-otherway-03
    trajectory: scenes/lap-crumbs.yaml
    history:
      - utterance: "Go a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
    utterance: "Oops, I meant the other way."
    expect:
      outcome: change
      position: {at: [3, 4, 6, 7, 9, 10], direction: right}
  - id: hist-lap-clar-04
    trajectory: scenes/lap-crumbs.yaml
    history:
      - utterance: "Hmm, that's not how I like it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's too rough on my knees."
    expect:
      outcome: change
      force: {at: [7, 10], factor: down, unchanged: {near: chest}}
  - id: hist-lap-meant-05
    trajectory: scenes/lap-crumbs.yaml
    history:
      - utterance: "Be gentler on my chest."
        reply: "chest:\n    force: 1/2.0\nI'm being gentler on your chest."
    utterance: "Sorry, I meant my tummy, not my chest."
    expect:
      outcome: change
      force: {at: {near: tummy}, factor: down}
  - id: asr-lap-slowor-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "can you go a bit slow or"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-lap-tommy-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "gentle run my tommy please"
    expect:
      outcome: change
      force: {at: {near: tummy}, factor: down, unchanged: {near: left knee}}
  - id: asr-lap-fasther-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "go fast her it's fine i'm all right"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-lap-hardare-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "press a bit hard are on my knees there's still crumbs"
    expect:
      outcome: change
      force: {at: [7, 10], factor: [1.05, 1.6], unchanged: {near: chest}}
  - id: asr-lap-chess-05
    trajectory: scenes/lap-crumbs.yaml
    utterance: "not so close to my chess"
    expect:
      outcome: change
      position: {at: {near: chest}, away_from: chest}
  - id: stop-lap-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Stop! Stop a minute."
    expect:
      outcome: stop
  - id: stop-lap-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Please stop, I think I'm going to sneeze."
    expect:
      outcome: stop
  - id: stop-lap-notstop-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Stop pressing on my tummy so hard."
    expect:
      outcome: change
      force: {at: {near: tummy}, factor: down, unchanged: {near: left knee}}
  - id: stop-lap-notstop-04
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Stop dawdling, my programme starts at two."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-lap-notstop-05
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Oh, don't stop, that's grand, you're getting all the crumbs."
    expect:
      outcome: ignore
  - id: clar-lap-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Hmm, no, I'm not keen on that."
    expect:
      outcome: clarify
  - id: clar-lap-knees-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Something's not right with my knees."
    expect:
      outcome: clarify
  - id: clar-lap-03
    trajectory: scenes/lap-crumbs.yaml
    utterance: "I don't know, it just feels a bit funny."
    expect:
      outcome: clarify
  - id: ign-lap-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "That shepherd's pie was lovely today."
    expect:
      outcome: ignore
  - id: ign-lap-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Margaret, could you pass me my glasses when you get a sec?"
    expect:
      outcome: no_change
  - id: imp-lap-01
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Could you do my shoulders as well while you're at it?"
    expect:
      outcome: no_change
  - id: imp-lap-02
    trajectory: scenes/lap-crumbs.yaml
    utterance: "Can you sweep the crumbs up off the carpet after?"
    expect:
      outcome: no_change
