# cases/heldout34: held-back set, never tune on it (see README.md)
# Voices (invented): Mavis, 80s, West Yorkshire dialect; Raj, lab engineer, terse;
# Lena, home carer speaking for her client; Bernie, chatty retired American;
# Priya, hedges a lot; Tomasz, strong accent, badly recognised (utterances are ASR output).
cases:
  - id: vel-scr-quicker-01
    note: "voice: Bernie"
    trajectory: scratching
    utterance: "Oh yes, right there, but zip back and forth quicker, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-third-02
    note: "voice: Raj"
    trajectory: scratching
    utterance: "Cut the overall speed by a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.62, 0.71]}
  - id: vel-scr-hurry-03
    note: "voice: Mavis"
    trajectory: scratching
    utterance: "You're dawdling, love, get a shift on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-tiny-04
    note: "voice: Priya"
    trajectory: scratching
    utterance: "I wonder, um, would it be possible to go just a tiny bit slower? Only if that's okay."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.97]}
  - id: frc-scr-harder-01
    note: "voice: Lena"
    trajectory: scratching
    utterance: "He can barely feel it, can you dig in a bit harder for him?"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-way-too-02
    note: "voice: Bernie"
    trajectory: scratching
    utterance: "Whoa, way too much pressure, you're gonna take my skin off!"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.6]}
  - id: frc-scr-times-03
    note: "voice: Raj"
    trajectory: scratching
    utterance: "One and a half times the force, please."
    expect:
      outcome: change
      force: {at: all, factor: [1.4, 1.6]}
  - id: pos-scr-up-01
    note: "voice: Mavis"
    trajectory: scratching
    utterance: "Go further up me arm, love, the itch is higher up."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-02
    note: "voice: Priya"
    trajectory: scratching
    utterance: "Could you perhaps not be quite so close to my wrist? It tickles a bit there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-toward-03
    note: "voice: Lena"
    trajectory: scratching
    utterance: "The itch is right on his wrist, can you get closer in to it?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-approach-01
    note: "voice: Raj"
    trajectory: scratching
    utterance: "Slower on the approach only."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: stage-scr-leaving-02
    note: "voice: Bernie"
    trajectory: scratching
    utterance: "And when you're all done and heading off, you can zip away as quick as you like, I don't mind."
    expect:
      outcome: change
      velocity: {at: [13], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-lighter-quicker-01
    note: "voice: Mavis"
    trajectory: scratching
    utterance: "Lighter and a bit quicker, love, it's like being sandpapered."
    expect:
      outcome: change
      force: {at: all, factor: down}
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-slower-up-02
    note: "voice: Priya"
    trajectory: scratching
    utterance: "Maybe a bit slower, and, um, also a bit further up toward my elbow, if you can?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-more-01
    note: "voice: Bernie"
    trajectory: scratching
    history:
      - utterance: "Press a little harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Ooh yeah, more of that!"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-revert-02
    note: "voice: Raj"
    trajectory: scratching
    history:
      - utterance: "Speed times two."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Revert the last change."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.65]}
  - id: hist-scr-meant-03
    note: "voice: Lena"
    trajectory: scratching
    history:
      - utterance: "Could you go nearer his wrist?"
        reply: "left wrist:\n    attract: 2.0\nI'm moving closer to his wrist."
    utterance: "Sorry, no, I meant nearer his elbow, that's where the itch is."
    expect:
      outcome: change
      position: {at: [4, 6, 8, 10, 12], toward: left elbow}
  - id: hist-scr-clar-answer-04
    note: "voice: Priya"
    trajectory: scratching
    history:
      - utterance: "Hmm, it's not really doing much for me."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "I suppose, well, harder? Could it be a bit harder?"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-quicker-01
    note: "voice: Tomasz"
    trajectory: scratching
    utterance: "can you go quick her please"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-lighter-02
    note: "voice: Tomasz"
    trajectory: scratching
    utterance: "less press her on the risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: asr-scr-up-03
    note: "voice: Tomasz"
    trajectory: scratching
    utterance: "go more up words the elbow please"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-01
    note: "voice: Bernie"
    trajectory: scratching
    utterance: "Okay, okay, stop, that's plenty, thank you!"
    expect:
      outcome: stop
  - id: stop-scr-02
    note: "voice: Raj"
    trajectory: scratching
    utterance: "Stop. Halt the motion."
    expect:
      outcome: stop
  - id: stop-scr-not-03
    note: "voice: Mavis"
    trajectory: scratching
    utterance: "Nay, don't stop yet, there's still an itch there."
    expect:
      outcome: no_change
  - id: clar-scr-01
    note: "voice: Lena"
    trajectory: scratching
    utterance: "He's pulling a face, I don't think he likes that."
    expect:
      outcome: clarify
  - id: clar-scr-02
    note: "voice: Raj"
    trajectory: scratching
    utterance: "Something's off with that."
    expect:
      outcome: clarify
  - id: ign-scr-01
    note: "voice: Lena"
    trajectory: scratching
    utterance: "Dad, d'you fancy the telly on once we're finished here?"
    expect:
      outcome: ignore
  - id: ign-scr-02
    note: "voice: Priya"
    trajectory: scratching
    utterance: "Sorry, I'm just, um, talking to myself, don't mind me."
    expect:
      outcome: ignore
  - id: imp-scr-01
    note: "voice: Bernie"
    trajectory: scratching
    utterance: "Could you do my back next, right in the middle? It's driving me nuts."
    expect:
      outcome: no_change
