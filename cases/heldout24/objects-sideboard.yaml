# cases/heldout24: held-back set, never tune on it (see README.md)
cases:
  - id: obj-sbd-vel-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Could you slow down a bit? I can't keep track of what you're doing."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-sbd-vel-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Crikey, you're taking forever over this sideboard, get a move on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-sbd-vel-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Ease off the speed when you go past the clock, it's an heirloom."
    expect:
      outcome: change
      velocity: {at: {near: carriage clock}, factor: down, unchanged: {near: table lamp}}
  - id: obj-sbd-frc-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "You hardly need to press at all, it's only a bit of dust."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-sbd-frc-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Press a bit harder round the fruit bowl, there's a sticky ring there."
    expect:
      outcome: change
      force: {at: {near: fruit bowl}, factor: up, unchanged: {near: table lamp}}
  - id: obj-sbd-frc-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Much gentler please, you're leaning on it like you're sanding it down."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-sbd-pos-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Get right in close to the fruit bowl, the dust collects round the bottom of it."
    expect:
      outcome: change
      position: {at: {near: fruit bowl}, toward: fruit bowl}
  - id: obj-sbd-pos-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "You're missing the bit next to the lamp, go nearer to it."
    expect:
      outcome: change
      position: {at: {near: table lamp}, toward: table lamp}
  - id: obj-sbd-pos-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Give our wedding picture plenty of room, it topples if you so much as breathe on it."
    expect:
      outcome: change
      position: {at: {near: wedding photo}, away_from: wedding photo}
  - id: obj-sbd-pos-04
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Not so close to the decanter, love, it's proper crystal."
    expect:
      outcome: change
      position: {at: {near: glass decanter}, away_from: glass decanter}
  - id: obj-sbd-dir-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Shift over to the left a touch, you're not quite reaching the end."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17], direction: left}
  - id: obj-sbd-dir-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Can you come a couple of inches towards me? You keep missing the front edge."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17], direction: back}
  - id: obj-sbd-stage-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Take your time coming over to the sideboard, no need to rush in."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-sbd-stage-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Once you're finished you can whizz back a bit quicker."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-sbd-stage-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "On the way back to your spot, slow right down, you're swinging round too fast."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-sbd-multi-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Slower and softer, please, it's not a race and that's not a scrubbing brush."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: obj-sbd-multi-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Be extra gentle round the wedding photo, but you can speed up overall."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: wedding photo}, factor: down, unchanged: {near: glass decanter}}
  - id: obj-sbd-multi-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Stay further away from the table lamp and go a bit slower near it too."
    expect:
      outcome: change
      velocity: {at: {near: table lamp}, factor: down, unchanged: {near: carriage clock}}
      position: {at: {near: table lamp}, away_from: table lamp}
  - id: obj-sbd-hist-01
    trajectory: scenes/sideboard-dusting.yaml
    history:
      - utterance: "Slow down a little, would you?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Bit slower again, if you don't mind."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-sbd-hist-02
    trajectory: scenes/sideboard-dusting.yaml
    history:
      - utterance: "Press harder, there's dust stuck on."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Oh no, that's far too heavy, put it back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.75]}
  - id: obj-sbd-hist-03
    trajectory: scenes/sideboard-dusting.yaml
    history:
      - utterance: "Move over a little to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
    utterance: "Wrong way, I meant the other left."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17], direction: right}
  - id: obj-sbd-hist-04
    trajectory: scenes/sideboard-dusting.yaml
    history:
      - utterance: "It's not right near the lamp."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the table lamp?"
    utterance: "You're going too close, the shade wobbles every time."
    expect:
      outcome: change
      position: {at: {near: table lamp}, away_from: table lamp}
  - id: obj-sbd-hist-05
    trajectory: scenes/sideboard-dusting.yaml
    history:
      - utterance: "Go slower by the clock."
        reply: "carriage clock:\n    velocity: 1/2.0\nI'll slow down near the carriage clock."
    utterance: "Sorry, I got muddled, it's the decanter I'm worried about, not the clock."
    expect:
      outcome: change
      velocity: {at: {near: glass decanter}, factor: down}
  - id: obj-sbd-asr-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "go a bit slow are near the carriage lock"
    expect:
      outcome: change
      velocity: {at: {near: carriage clock}, factor: down, unchanged: {near: table lamp}}
  - id: obj-sbd-asr-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "you can push harder round the through bowl"
    expect:
      outcome: change
      force: {at: {near: fruit bowl}, factor: up, unchanged: {near: table lamp}}
  - id: obj-sbd-asr-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "go jen tell round the table lamb"
    expect:
      outcome: change
      force: {at: {near: table lamp}, factor: down, unchanged: {near: carriage clock}}
  - id: obj-sbd-asr-04
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "fast or please your dawdling"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-sbd-stop-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Stop! The lamp's going to topple!"
    expect:
      outcome: stop
  - id: obj-sbd-stop-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Please stop now, that'll do the sideboard for today."
    expect:
      outcome: stop
  - id: obj-sbd-stop-03
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Stop rushing past the wedding photo."
    expect:
      outcome: change
      velocity: {at: {near: wedding photo}, factor: down, unchanged: {near: glass decanter}}
  - id: obj-sbd-stop-04
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Don't stop, you're doing a grand job on the sideboard."
    expect:
      outcome: ignore
  - id: obj-sbd-clar-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Hmm, that's not how my mother used to dust it."
    expect:
      outcome: clarify
  - id: obj-sbd-clar-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Something's off when you get to the clock."
    expect:
      outcome: clarify
  - id: obj-sbd-ign-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "That clock was a wedding present, you know, nineteen sixty-eight."
    expect:
      outcome: ignore
  - id: obj-sbd-imp-01
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Could you polish the silver candlesticks while you're there?"
    expect:
      outcome: no_change
  - id: obj-sbd-imp-02
    trajectory: scenes/sideboard-dusting.yaml
    utterance: "Make the duster a bit damper, would you?"
    expect:
      outcome: no_change
