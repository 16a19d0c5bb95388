# cases/heldout29: held-back set, never tune on it (see README.md)
cases:
  - id: obj-pub-vel-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Come on, pick up the pace, we open again at five."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-pub-vel-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Whoa, way too fast, you'll have the beer mats flying off."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: obj-pub-vel-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Slow right down when you're going past the card machine."
    expect:
      outcome: change
      velocity: {at: {near: card machine}, factor: down, unchanged: [4, 12, 14, 19, 21]}
  - id: obj-pub-vel-04
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Knock the speed down by about a quarter, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.7, 0.8]}
  - id: obj-pub-frc-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Put a bit more elbow grease into it, the whole bar's tacky."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-pub-frc-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Lighter round the tip jar, it's only a flimsy plastic tub."
    expect:
      outcome: change
      force: {at: {near: tip jar}, factor: down, unchanged: [4, 8, 12, 14, 20]}
  - id: obj-pub-frc-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Scrub harder by the beer taps, there's sticky lager all round the bottom."
    expect:
      outcome: change
      force: {at: {near: beer taps}, factor: up, unchanged: [6, 9, 12, 15]}
  - id: obj-pub-pos-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Get right in by the ice bucket, there's a puddle under it."
    expect:
      outcome: change
      position: {at: {near: ice bucket}, toward: ice bucket}
  - id: obj-pub-pos-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Give the menu stand a wide berth, it topples if you look at it."
    expect:
      outcome: change
      position: {at: {near: menu stand}, away_from: menu stand}
  - id: obj-pub-pos-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Mind the glasses, don't go so near them."
    expect:
      outcome: change
      position: {at: {near: pint glasses}, away_from: pint glasses}
  - id: obj-pub-pos-04
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Reach a bit further forward, you're leaving the back edge dirty."
    expect:
      outcome: change
      position: {at: [5, 9, 13, 17, 21], direction: forward}
  - id: obj-pub-pos-05
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Can you shift the whole thing right a few centimetres?"
    expect:
      outcome: change
      position: {at: [5, 9, 13, 17, 21], direction: right}
  - id: obj-pub-pos-06
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Closer to the peanuts please, there's salt everywhere round that bowl."
    expect:
      outcome: change
      position: {at: {near: bowl of peanuts}, toward: bowl of peanuts}
  - id: obj-pub-stage-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "When you're done and lifting away, you can speed up a fair bit."
    expect:
      outcome: change
      velocity: {at: [22, 23], factor: up, unchanged: [6, 9, 12, 15, 18]}
  - id: obj-pub-stage-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Take the approach more slowly, you came swinging in there."
    expect:
      outcome: change
      velocity: {at: [2, 3], factor: down, unchanged: [8, 12, 15, 18]}
  - id: obj-pub-multi-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Faster and harder, this isn't a museum piece."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: obj-pub-multi-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Slow down a touch and keep away from the ice bucket."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: ice bucket}, away_from: ice bucket}
  - id: obj-pub-multi-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Ease off the pressure near the card machine, but speed up everywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: card machine}, factor: down, unchanged: [4, 12, 14, 19, 21]}
  - id: obj-pub-hist-01
    trajectory: scenes/pub-bar-top.yaml
    history:
      - utterance: "Go faster past the menu stand."
        reply: "menu stand:\n    velocity: 2.0\nI'm speeding up by the menu stand."
    utterance: "Yeah, that's better, give it a tad more again."
    expect:
      outcome: change
      velocity: {at: {near: menu stand}, factor: up, unchanged: [6, 9, 17, 20]}
  - id: obj-pub-hist-02
    trajectory: scenes/pub-bar-top.yaml
    history:
      - utterance: "Press harder by the bowl of peanuts."
        reply: "bowl of peanuts:\n    force: 2.0\nI'll press harder by the bowl of peanuts."
    utterance: "No, sorry, I meant by the taps."
    expect:
      outcome: change
      force: {at: {near: beer taps}, factor: up, unchanged: [4, 10, 12, 15]}
  - id: obj-pub-hist-03
    trajectory: scenes/pub-bar-top.yaml
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    utterance: "Hmm, that's too slow now, somewhere in between."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.2, 1.8]}
  - id: obj-pub-hist-04
    trajectory: scenes/pub-bar-top.yaml
    history:
      - utterance: "I'm not keen on that bit by the taps."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the beer taps?"
    utterance: "You're bearing down too hard round the bottom of them."
    expect:
      outcome: change
      force: {at: {near: beer taps}, factor: down, unchanged: [6, 9, 12, 15]}
  - id: obj-pub-asr-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "slow down buy the ice book it"
    expect:
      outcome: change
      velocity: {at: {near: ice bucket}, factor: down, unchanged: [4, 8, 11, 19, 21]}
  - id: obj-pub-asr-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "press hard her on the whole bar"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-pub-asr-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "get closer to the tip draw there's a spill"
    expect:
      outcome: change
      position: {at: {near: tip jar}, toward: tip jar}
  - id: obj-pub-asr-04
    trajectory: scenes/pub-bar-top.yaml
    utterance: "go a bit slow are near the card mushing"
    expect:
      outcome: change
      velocity: {at: {near: card machine}, factor: down, unchanged: [4, 12, 14, 19, 21]}
  - id: obj-pub-stop-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Stop! There's still a full pint sitting on there."
    expect:
      outcome: stop
  - id: obj-pub-stop-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Okay, stop now please, the brewery delivery's here."
    expect:
      outcome: stop
  - id: obj-pub-stop-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Stop rushing past the bowl of peanuts, you'll send them everywhere."
    expect:
      outcome: change
      velocity: {at: {near: bowl of peanuts}, factor: down, unchanged: [10, 12, 14, 17]}
  - id: obj-pub-clar-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Nah mate, that's not it at all."
    expect:
      outcome: clarify
  - id: obj-pub-clar-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "That looks a bit iffy round the ice bucket."
    expect:
      outcome: clarify
  - id: obj-pub-clar-03
    trajectory: scenes/pub-bar-top.yaml
    utterance: "I'm not sure about that, you know?"
    expect:
      outcome: clarify
  - id: obj-pub-ign-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Quiz night's been dead ever since the football started."
    expect:
      outcome: ignore
  - id: obj-pub-ign-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Dave, can you change the barrel on the Guinness?"
    expect:
      outcome: ignore
  - id: obj-pub-imp-01
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Wipe round the dartboard too while you're over there."
    expect:
      outcome: no_change
  - id: obj-pub-imp-02
    trajectory: scenes/pub-bar-top.yaml
    utterance: "Slow down by the glass washer, the door's hanging open."
    expect:
      outcome: no_change
