# cases/heldout26: held-back set, never tune on it (see README.md)
# Scene: filing hard skin off both heels and a big toe (feet up on a footstool; has a frame).
cases:
  - id: vel-heel-touch-slower-01
    trajectory: scenes/heel-file.yaml
    utterance: "Could you slow down just a touch? It's making me a bit nervous."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-heel-get-a-move-on-02
    trajectory: scenes/heel-file.yaml
    utterance: "You can get a move on, love, we haven't got all day."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-heel-toe-slower-03
    trajectory: scenes/heel-file.yaml
    utterance: "Go slower round the big toe, that's a fiddly bit."
    expect:
      outcome: change
      velocity: {at: {near: right big toe}, factor: down, unchanged: {near: right heel}}
  - id: vel-heel-twenty-percent-04
    trajectory: scenes/heel-file.yaml
    utterance: "Try it about twenty percent quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-heel-carer-left-faster-05
    trajectory: scenes/heel-file.yaml
    utterance: "On her left heel you can go a fair bit faster, that one's not so sore."
    expect:
      outcome: change
      velocity: {at: {near: left heel}, factor: up, unchanged: {near: right heel}}
  - id: frc-heel-carer-leather-01
    trajectory: scenes/heel-file.yaml
    utterance: "Mum's heels are like old leather, you can press a lot harder than that."
    expect:
      outcome: change
      force: {at: [4, 5, 6, 7, 8, 15, 16, 17, 18, 19], factor: [1.7, 3.0]}
  - id: frc-heel-go-easy-02
    trajectory: scenes/heel-file.yaml
    utterance: "Ooh, go easy, that's a bit rough."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-heel-corn-toe-03
    trajectory: scenes/heel-file.yaml
    utterance: "Lighter on the big toe please, I've got a corn there."
    expect:
      outcome: change
      force: {at: {near: right big toe}, factor: down, unchanged: {near: right heel}}
  - id: frc-heel-half-pressure-04
    trajectory: scenes/heel-file.yaml
    utterance: "Could you do it with about half the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.56]}
  - id: frc-heel-lean-left-05
    trajectory: scenes/heel-file.yaml
    utterance: "You can lean on that left heel a bit more, it's the worst one."
    expect:
      outcome: change
      force: {at: {closest: left heel, count: 5}, factor: [1.05, 1.6], unchanged: {near: right heel}}
  - id: pos-heel-over-left-01
    trajectory: scenes/heel-file.yaml
    utterance: "Shift over to my left a little, you're right on the edge."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-heel-lower-crack-02
    trajectory: scenes/heel-file.yaml
    utterance: "Lower down, right at the bottom of the heel where it's all cracked."
    expect:
      outcome: change
      position: {at: {near: right heel}, direction: down}
  - id: pos-heel-ingrown-03
    trajectory: scenes/heel-file.yaml
    utterance: "Keep off the nail on my big toe, it's ingrown."
    expect:
      outcome: change
      position: {at: {near: right big toe}, away_from: right big toe}
  - id: pos-heel-higher-04
    trajectory: scenes/heel-file.yaml
    utterance: "Bit higher, you're nearly off the end of my foot."
    expect:
      outcome: change
      position: {at: all, direction: up}
  - id: pos-heel-toe-joint-05
    trajectory: scenes/heel-file.yaml
    utterance: "Get in closer to the big toe, the hard skin's right by the joint."
    expect:
      outcome: change
      position: {at: {near: right big toe}, toward: right big toe}
  - id: stage-heel-slow-start-01
    trajectory: scenes/heel-file.yaml
    utterance: "Come in nice and slow at the start, I don't like things rushing at my feet."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19]}
  - id: stage-heel-whip-away-02
    trajectory: scenes/heel-file.yaml
    utterance: "Once you've done, you can whip away a bit quicker."
    expect:
      outcome: change
      velocity: {at: [20, 21], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19]}
  - id: stage-heel-faster-over-03
    trajectory: scenes/heel-file.yaml
    utterance: "Could you speed up while you're coming over to me? The filing speed is fine."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19]}
  - id: stage-heel-steady-after-04
    trajectory: scenes/heel-file.yaml
    utterance: "Take it slower going away afterwards, I don't want you catching the stool."
    expect:
      outcome: change
      velocity: {at: [20, 21], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19]}
  - id: multi-heel-slower-softer-01
    trajectory: scenes/heel-file.yaml
    utterance: "Slower, and not quite so hard."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.55, 0.95]}
  - id: multi-heel-left-steady-02
    trajectory: scenes/heel-file.yaml
    utterance: "Bit more to the left and take it steady."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: all, direction: left}
  - id: multi-heel-firm-heel-slow-toe-03
    trajectory: scenes/heel-file.yaml
    utterance: "Press firmer on the right heel, but go slower over the big toe."
    expect:
      outcome: change
      velocity: {at: {near: right big toe}, factor: down, unchanged: {near: right heel}}
      force: {at: {near: right heel}, factor: up, unchanged: {near: right big toe}}
  - id: multi-heel-zip-elbow-grease-04
    trajectory: scenes/heel-file.yaml
    utterance: "Zip in and out faster, and put a little more elbow grease into the filing."
    expect:
      outcome: change
      velocity: {at: [1, 2, 20, 21], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-heel-tad-more-01
    trajectory: scenes/heel-file.yaml
    history:
      - utterance: "Slow down a bit, would you?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Mm, a tad more than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-heel-put-back-02
    trajectory: scenes/heel-file.yaml
    history:
      - utterance: "Press harder on my right heel."
        reply: "right heel:\n    force: 2.0\nI'm pressing harder on your right heel."
    utterance: "Hmm, no, that's worse, put it back the way it was before."
    expect:
      outcome: change
      force: {at: {closest: right heel, count: 5}, factor: [0.4, 0.65], unchanged: {near: right big toe}}
  - id: hist-heel-wrong-way-03
    trajectory: scenes/heel-file.yaml
    history:
      - utterance: "A touch to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "No, wrong way, the other way."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: hist-heel-answer-nail-04
    trajectory: scenes/heel-file.yaml
    history:
      - utterance: "That's not right on my big toe."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your big toe?"
    utterance: "It keeps catching the nail, stay further off it."
    expect:
      outcome: change
      position: {at: {near: right big toe}, away_from: right big toe}
  - id: hist-heel-meant-left-05
    trajectory: scenes/heel-file.yaml
    history:
      - utterance: "Gentler on the heel."
        reply: "right heel:\n    force: 1/2.0\nI'm being gentler on your right heel."
    utterance: "No, I meant the left heel, the right one's fine."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down}
  - id: asr-heel-harder-heal-01
    trajectory: scenes/heel-file.yaml
    utterance: "press hard are on the right heal"
    expect:
      outcome: change
      force: {at: {near: right heel}, factor: up, unchanged: {near: right big toe}}
  - id: asr-heel-gentle-tow-02
    trajectory: scenes/heel-file.yaml
    utterance: "jen tell on the big tow please"
    expect:
      outcome: change
      force: {at: {near: right big toe}, factor: down, unchanged: {near: right heel}}
  - id: asr-heel-lift-03
    trajectory: scenes/heel-file.yaml
    utterance: "a bit more to the lift"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: asr-heel-your-to-fast-04
    trajectory: scenes/heel-file.yaml
    utterance: "whoa your going to fast for my liking"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-heel-sore-bit-01
    trajectory: scenes/heel-file.yaml
    utterance: "Ow! Stop, stop, that's the sore bit."
    expect:
      outcome: stop
  - id: stop-heel-loo-02
    trajectory: scenes/heel-file.yaml
    utterance: "Can you stop now please, I need to spend a penny."
    expect:
      outcome: stop
  - id: stop-heel-not-stop-pressing-03
    trajectory: scenes/heel-file.yaml
    utterance: "You can stop pressing so hard on the left heel."
    expect:
      outcome: change
      force: {at: {near: left heel}, factor: down, unchanged: {near: right heel}}
  - id: stop-heel-dont-stop-04
    trajectory: scenes/heel-file.yaml
    utterance: "Don't stop yet, that feels lovely."
    expect:
      outcome: no_change
  - id: clar-heel-funny-01
    trajectory: scenes/heel-file.yaml
    utterance: "Ooh, that feels ever so funny."
    expect:
      outcome: clarify
  - id: clar-heel-not-sure-02
    trajectory: scenes/heel-file.yaml
    utterance: "Hmm, I'm not sure about that, dear."
    expect:
      outcome: clarify
  - id: clar-heel-left-wrong-03
    trajectory: scenes/heel-file.yaml
    utterance: "Something's not right with my left heel."
    expect:
      outcome: clarify
  - id: ign-heel-best-feature-01
    trajectory: scenes/heel-file.yaml
    utterance: "My feet were always my best feature, you know."
    expect:
      outcome: ignore
  - id: ign-heel-kettle-02
    trajectory: scenes/heel-file.yaml
    utterance: "Sandra, can you pop the kettle on while this finishes?"
    expect:
      outcome: ignore
  - id: ign-heel-weather-03
    trajectory: scenes/heel-file.yaml
    utterance: "Is it still chucking it down out there?"
    expect:
      outcome: ignore
  - id: imp-heel-finer-file-01
    trajectory: scenes/heel-file.yaml
    utterance: "Can you swap to a finer file?"
    expect:
      outcome: no_change
  - id: imp-heel-fingernails-02
    trajectory: scenes/heel-file.yaml
    utterance: "Do my fingernails after this, would you?"
    expect:
      outcome: no_change
