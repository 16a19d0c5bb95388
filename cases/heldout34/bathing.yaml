# cases/heldout34: held-back set, never tune on it (see README.md)
# Voices (invented): Mavis, 80s, West Yorkshire dialect; Raj, lab engineer, terse;
# Lena, home carer speaking for her client; Bernie, chatty retired American;
# Priya, hedges a lot; Tomasz, strong accent, badly recognised (utterances are ASR output).
cases:
  - id: vel-bath-slower-01
    note: "voice: Mavis"
    trajectory: bathing
    utterance: "Ooh, steady on, love, you're going at it like the clappers. Slow down a bit, will you?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-faster-02
    note: "voice: Raj"
    trajectory: bathing
    utterance: "Bump the speed up twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-bath-elbow-slower-03
    note: "voice: Priya"
    trajectory: bathing
    utterance: "Um, I think maybe, if you don't mind, you could go a little slower when you get up by my elbow?"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.55, 0.97], unchanged: {near: left wrist}}
  - id: vel-bath-faster-04
    note: "voice: Bernie"
    trajectory: bathing
    utterance: "You know what, you could honestly pick up the pace quite a bit, my program starts at four."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: frc-bath-gentler-01
    note: "voice: Lena"
    trajectory: bathing
    utterance: "She's wincing a bit, could you ease off the pressure for her?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-firmer-02
    note: "voice: Mavis"
    trajectory: bathing
    utterance: "Put a bit more welly into it, pet, I can hardly feel that cloth."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-wrist-03
    note: "voice: Priya"
    trajectory: bathing
    utterance: "Sorry, it's, um, it's maybe a touch too hard on my wrist bone?"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: pos-bath-toward-wrist-01
    note: "voice: Bernie"
    trajectory: bathing
    utterance: "Could you get in a little closer around my wrist? I always get dry skin there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-bath-away-elbow-02
    note: "voice: Lena"
    trajectory: bathing
    utterance: "Can you keep a bit further away from his elbow? He's funny about it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-down-wrist-03
    note: "voice: Mavis"
    trajectory: bathing
    utterance: "Come down a bit further towards me wrist, love, you're missing the bottom end."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-approach-01
    note: "voice: Priya"
    trajectory: bathing
    utterance: "When you're first coming over to me, could you maybe come in a bit slower? It makes me a bit jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-leaving-02
    note: "voice: Raj"
    trajectory: bathing
    utterance: "After the final stroke, retract at double speed."
    expect:
      outcome: change
      velocity: {at: [18], factor: [1.7, 2.1], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-softer-slower-01
    note: "voice: Bernie"
    trajectory: bathing
    utterance: "Oh boy, that's way too rough and kind of rushed too, softer and slower, please."
    expect:
      outcome: change
      force: {at: all, factor: down}
      velocity: {at: all, factor: down}
  - id: multi-bath-faster-wrist-02
    note: "voice: Raj"
    trajectory: bathing
    utterance: "Speed up overall, and halve the force at the wrist."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left wrist}, factor: [0.4, 0.7], unchanged: {near: left elbow}}
  - id: hist-bath-more-01
    note: "voice: Mavis"
    trajectory: bathing
    history:
      - utterance: "Slow down a touch, love."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit more than that, it's still too quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-undo-02
    note: "voice: Priya"
    trajectory: bathing
    history:
      - utterance: "Press harder on my arm."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Oh, hmm, actually, could you maybe put it back how it was? That's a bit much."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.7]}
  - id: hist-bath-clar-answer-03
    note: "voice: Lena"
    trajectory: bathing
    history:
      - utterance: "Mum says it feels a bit funny round her elbow."
        reply: "global:\n    clarification: true\nWhat would she like me to change about her elbow?"
    utterance: "She'd like it gentler there, she's got arthritis in that joint."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-other-way-04
    note: "voice: Bernie"
    trajectory: bathing
    history:
      - utterance: "Stay away from my wrist a little."
        reply: "left wrist:\n    attract: 1/1.5\nI'm keeping a little further from your wrist."
    utterance: "No, no, the other way, I want you nearer to it!"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: asr-bath-slower-01
    note: "voice: Tomasz"
    trajectory: bathing
    utterance: "can you go a little slow or please"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.97]}
  - id: asr-bath-gentle-wrist-02
    note: "voice: Tomasz"
    trajectory: bathing
    utterance: "jen till around the risk please is sore"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-harder-elbow-03
    note: "voice: Tomasz"
    trajectory: bathing
    utterance: "you can press hard are by the elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-01
    note: "voice: Mavis"
    trajectory: bathing
    utterance: "Stop! Stop it, love, that's hurting me."
    expect:
      outcome: stop
  - id: stop-bath-02
    note: "voice: Lena"
    trajectory: bathing
    utterance: "Can you stop, please? She needs the loo."
    expect:
      outcome: stop
  - id: stop-bath-not-03
    note: "voice: Lena"
    trajectory: bathing
    utterance: "You can stop digging into his elbow like that."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: clar-bath-01
    note: "voice: Bernie"
    trajectory: bathing
    utterance: "Hmm, I dunno, that's just not the way the nurse does it."
    expect:
      outcome: clarify
  - id: clar-bath-02
    note: "voice: Priya"
    trajectory: bathing
    utterance: "Ooh, it feels sort of, I don't know, strange by my elbow."
    expect:
      outcome: clarify
  - id: ign-bath-01
    note: "voice: Mavis"
    trajectory: bathing
    utterance: "Our Jean's coming round for her tea later, you know."
    expect:
      outcome: ignore
  - id: ign-bath-02
    note: "voice: Bernie"
    trajectory: bathing
    utterance: "My grandson builds robots, you know, not as big as you though."
    expect:
      outcome: ignore
  - id: imp-bath-01
    note: "voice: Lena"
    trajectory: bathing
    utterance: "Could you make the water a little warmer for her? She's shivering."
    expect:
      outcome: no_change
