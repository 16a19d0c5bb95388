# cases/dev5: held-back set, never tune on it (see README.md)
# writer A: built-in bathing scenario
cases:
  - id: vel-bath-steady-01
    trajectory: bathing
    utterance: "Ooh, steady on, that's a bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-quicker-02
    trajectory: bathing
    utterance: "You can go quicker than that, I'm not made of glass."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-elbow-03
    trajectory: bathing
    utterance: "Take your time going over the elbow, there's no rush there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-grease-01
    trajectory: bathing
    utterance: "Put a bit more elbow grease into it, you're barely touching me."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-bath-wrist-02
    trajectory: bathing
    utterance: "My wrist is a bit tender today, so go easy on it."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-elbow-03
    trajectory: bathing
    utterance: "Could you scrub a little firmer round the elbow? The skin gets dry and flaky there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.05, 1.8], unchanged: {near: left wrist}}
  - id: pos-bath-past-elbow-01
    trajectory: bathing
    utterance: "Can you wash further up, past my elbow? That bit never gets done."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-wristbone-02
    trajectory: bathing
    utterance: "Not so close to the wrist bone, I banged it on the door yesterday."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    utterance: "When you're coming in at the start, slow right down, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-between-02
    trajectory: bathing
    utterance: "Each time you lift off and go back to the wrist, that bit can be quicker."
    expect:
      outcome: change
      velocity: {at: [5, 6, 9, 10, 13, 14], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-feather-01
    trajectory: bathing
    utterance: "Slow down and press a little harder, it's like being tickled with a feather."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-bath-softelbow-02
    trajectory: bathing
    utterance: "Quicker on the whole, but softer round my elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-lighter-01
    trajectory: bathing
    history:
      - utterance: "Could you press a bit lighter?"
        reply: "global:\n    force: 1/1.5\nI'll press a little lighter."
    utterance: "Still a tad heavy-handed, if I'm honest."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-bath-undo-02
    trajectory: bathing
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "No, no, that's worse, go back to how you were."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.62]}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    history:
      - utterance: "Slow down at my wrist."
        reply: "left wrist:\n    velocity: 1/2.0\nI'll slow down at your wrist."
    utterance: "Sorry, I got muddled, I meant the elbow, not the wrist."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down}
  - id: asr-bath-slowor-01
    trajectory: bathing
    utterance: "could you go a bit slow or"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-hardher-02
    trajectory: bathing
    utterance: "press hard her around my elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-watch-01
    trajectory: bathing
    utterance: "Stop, stop, the cloth's caught on my watch strap!"
    expect:
      outcome: stop
  - id: stop-bath-pushing-02
    trajectory: bathing
    utterance: "You can stop pushing down so much, it's only a wash."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-dontstop-03
    trajectory: bathing
    utterance: "Don't stop, that's lovely and warm."
    expect:
      outcome: ignore
  - id: clar-bath-whatever-01
    trajectory: bathing
    utterance: "Ooh, I don't like that, whatever that was."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-02
    trajectory: bathing
    utterance: "Something's not quite right around my elbow."
    expect:
      outcome: clarify
  - id: ign-bath-daughter-01
    trajectory: bathing
    utterance: "My daughter usually does this for me on a Sunday afternoon."
    expect:
      outcome: ignore
  - id: imp-bath-water-01
    trajectory: bathing
    utterance: "Could you warm the water up? It's gone cold on me."
    expect:
      outcome: no_change
  - id: imp-bath-feet-02
    trajectory: bathing
    utterance: "Do my feet as well while you're at it."
    expect:
      outcome: no_change
