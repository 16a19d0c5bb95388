# cases/heldout21: held-back set, never tune on it (see README.md)
cases:
  - id: obj-hrl-vel-01
    trajectory: scenes/handrail.yaml
    utterance: "Could you get a move on? At this rate we'll be here all afternoon."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-hrl-vel-02
    trajectory: scenes/handrail.yaml
    utterance: "Just ease off the speed a touch, the whole banister's rattling."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-hrl-vel-03
    trajectory: scenes/handrail.yaml
    utterance: "Take it nice and slow going past the light switch, I don't want it knocked off."
    expect:
      outcome: change
      velocity: {at: {near: light switch}, factor: down, unchanged: {near: stair gate}}
  - id: obj-hrl-vel-04
    trajectory: scenes/handrail.yaml
    utterance: "Try it about thirty percent slower than you're going now."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.65, 0.75]}
  - id: obj-hrl-frc-01
    trajectory: scenes/handrail.yaml
    utterance: "Put some elbow grease into it, there's years of grime on that rail."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-hrl-frc-02
    trajectory: scenes/handrail.yaml
    utterance: "Press a little harder round the bracket, it's all sticky there."
    expect:
      outcome: change
      force: {at: {near: rail bracket}, factor: [1.03, 1.6], unchanged: {near: newel post}}
  - id: obj-hrl-frc-03
    trajectory: scenes/handrail.yaml
    utterance: "Ease up on the pressure by the stair gate, it's only plastic and it bends."
    expect:
      outcome: change
      force: {at: {near: stair gate}, factor: down, unchanged: {near: rail bracket}}
  - id: obj-hrl-pos-rep-01
    trajectory: scenes/handrail.yaml
    utterance: "Give the rail bracket a wide berth, you keep catching the screw heads."
    expect:
      outcome: change
      position: {at: {near: rail bracket}, away_from: rail bracket}
  - id: obj-hrl-pos-att-01
    trajectory: scenes/handrail.yaml
    utterance: "Get right in close to the newel post, that's where everyone grabs it."
    expect:
      outcome: change
      position: {at: {near: newel post}, toward: newel post}
  - id: obj-hrl-pos-att-02
    trajectory: scenes/handrail.yaml
    utterance: "Could you work a bit nearer the light switch? There's mucky fingerprints all round it."
    expect:
      outcome: change
      position: {at: {near: light switch}, toward: light switch}
  - id: obj-hrl-pos-dir-01
    trajectory: scenes/handrail.yaml
    utterance: "Lift it up a touch, you're catching the spindles underneath."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: obj-hrl-pos-dir-02
    trajectory: scenes/handrail.yaml
    utterance: "Shift over to the right a little, you're brushing the wallpaper."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-hrl-pos-dir-03
    trajectory: scenes/handrail.yaml
    utterance: "Could you bring the whole thing back a couple of centimetres?"
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-hrl-stage-01
    trajectory: scenes/handrail.yaml
    utterance: "Take your time coming over to the stairs."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: obj-hrl-stage-02
    trajectory: scenes/handrail.yaml
    utterance: "Once you're finished you can whizz back to your corner a bit quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: [1.05, 1.7], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: obj-hrl-stage-03
    trajectory: scenes/handrail.yaml
    utterance: "Don't rush off at the end, go steady on the way back."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: obj-hrl-multi-01
    trajectory: scenes/handrail.yaml
    utterance: "Slower and a bit gentler, please, it's an old banister."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-hrl-multi-02
    trajectory: scenes/handrail.yaml
    utterance: "Speed up along the rail but keep well away from the picture frame."
    expect:
      outcome: change
      velocity: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], factor: up}
      position: {at: {near: picture frame}, away_from: picture frame}
  - id: obj-hrl-multi-03
    trajectory: scenes/handrail.yaml
    utterance: "Press harder on the newel post and go slower there too."
    expect:
      outcome: change
      velocity: {at: {near: newel post}, factor: down, unchanged: {near: rail bracket}}
      force: {at: {near: newel post}, factor: up, unchanged: {near: rail bracket}}
  - id: obj-hrl-hist-01
    trajectory: scenes/handrail.yaml
    history:
      - utterance: "Go a bit faster."
        reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
    utterance: "Go on, a bit more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: obj-hrl-hist-02
    trajectory: scenes/handrail.yaml
    history:
      - utterance: "Be gentler near the light switch."
        reply: "light switch:\n    force: 1/2.0\nI'll be gentler near the light switch."
    utterance: "No, sorry, I meant by the stair gate."
    expect:
      outcome: change
      force: {at: {near: stair gate}, factor: down}
  - id: obj-hrl-hist-03
    trajectory: scenes/handrail.yaml
    history:
      - utterance: "Press a lot harder."
        reply: "global:\n    force: 2.5\nI'm pressing a lot harder."
    utterance: "Oh no, that's far too much, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.35, 0.45]}
  - id: obj-hrl-hist-04
    trajectory: scenes/handrail.yaml
    history:
      - utterance: "Shift it to the left a bit."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
    utterance: "Other way, love, the other way."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-hrl-hist-05
    trajectory: scenes/handrail.yaml
    history:
      - utterance: "That's not right at all."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's the speed, you're rushing it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-hrl-asr-01
    trajectory: scenes/handrail.yaml
    utterance: "go slower by the Noel post"
    expect:
      outcome: change
      velocity: {at: {near: newel post}, factor: down, unchanged: {near: stair gate}}
  - id: obj-hrl-asr-02
    trajectory: scenes/handrail.yaml
    utterance: "press hard her on the rail racket"
    expect:
      outcome: change
      force: {at: {near: rail bracket}, factor: up, unchanged: {near: newel post}}
  - id: obj-hrl-asr-03
    trajectory: scenes/handrail.yaml
    utterance: "keep a way from the pitcher frame please"
    expect:
      outcome: change
      position: {at: {near: picture frame}, away_from: picture frame}
  - id: obj-hrl-asr-04
    trajectory: scenes/handrail.yaml
    utterance: "be gentle around the lights which"
    expect:
      outcome: change
      force: {at: {near: light switch}, factor: down, unchanged: {near: stair gate}}
  - id: obj-hrl-stop-01
    trajectory: scenes/handrail.yaml
    utterance: "Stop! The cat's on the stairs!"
    expect:
      outcome: stop
  - id: obj-hrl-stop-02
    trajectory: scenes/handrail.yaml
    utterance: "Right, please stop now, that'll do for today."
    expect:
      outcome: stop
  - id: obj-hrl-stop-not-01
    trajectory: scenes/handrail.yaml
    utterance: "Can you stop pushing down so hard on it?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-hrl-stop-not-02
    trajectory: scenes/handrail.yaml
    utterance: "Stop going so close to the stair gate, you'll knock it open."
    expect:
      outcome: change
      position: {at: {near: stair gate}, away_from: stair gate}
  - id: obj-hrl-clar-01
    trajectory: scenes/handrail.yaml
    utterance: "Hmm, that doesn't look quite right to me."
    expect:
      outcome: clarify
  - id: obj-hrl-clar-02
    trajectory: scenes/handrail.yaml
    utterance: "Something's a bit off round the picture frame."
    expect:
      outcome: clarify
  - id: obj-hrl-ign-01
    trajectory: scenes/handrail.yaml
    utterance: "My late husband put this banister up in nineteen seventy-four, you know."
    expect:
      outcome: ignore
  - id: obj-hrl-imp-01
    trajectory: scenes/handrail.yaml
    utterance: "Go slower round the smoke alarm."
    expect:
      outcome: no_change
