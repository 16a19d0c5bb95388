# cases/heldout23: held-back set, never tune on it (see README.md)
cases:
  - id: obj-loo-vel-faster-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Gosh, you're slow today. Speed it up."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-loo-vel-half-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Half the speed, please, my eyes can't keep up with you."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
  - id: obj-loo-vel-twentypercent-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Go about twenty percent quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: obj-loo-vel-tissues-04
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "You can whip past the box of tissues a bit quicker, there's nothing to clean there."
    expect:
      outcome: change
      velocity: {at: {near: box of tissues}, factor: up, unchanged: {near: flush button}}
  - id: obj-loo-frc-much-firmer-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Much firmer, there's limescale on it."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: obj-loo-frc-lighter-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Lighter touch, please, it's only a cheap plastic shelf."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-loo-frc-flush-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Go easy on the pressure around the flush button, it sticks if you push it."
    expect:
      outcome: change
      force: {at: {near: flush button}, factor: down, unchanged: {near: spare loo rolls}}
  - id: obj-loo-pos-toward-freshener-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Could you get right in around the air freshener? It leaves a ring."
    expect:
      outcome: change
      position: {at: {near: air freshener}, toward: air freshener}
  - id: obj-loo-pos-toward-rolls-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Closer to the loo rolls, the dust collects behind them."
    expect:
      outcome: change
      position: {at: {near: spare loo rolls}, toward: spare loo rolls}
  - id: obj-loo-pos-away-flush-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Don't get too close to the flush button, you'll set it off."
    expect:
      outcome: change
      position: {at: {near: flush button}, away_from: flush button}
  - id: obj-loo-pos-away-tissues-04
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Mind the tissue box, give it a bit more room."
    expect:
      outcome: change
      position: {at: {near: box of tissues}, away_from: box of tissues}
  - id: obj-loo-shift-right-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Shift across to the right a little."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-loo-shift-forward-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Reach further forward, nearer the wall, please."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-loo-stage-approach-slower-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Ease off the speed as you come in to start."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: obj-loo-stage-retreat-faster-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "When you've finished you can whizz back to your spot quicker."
    expect:
      outcome: change
      velocity: {at: [15, 16], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - id: obj-loo-multi-faster-harder-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Quicker, and press a bit harder too."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-loo-multi-freshener-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Slow down near the air freshener and keep further away from it as well."
    expect:
      outcome: change
      velocity: {at: {near: air freshener}, factor: down, unchanged: {near: flush button}}
      position: {at: {near: air freshener}, away_from: air freshener}
  - id: obj-loo-multi-left-gentler-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Move a touch to the left and go gentler overall."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: all, direction: left}
  - id: obj-loo-hist-slower-still-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Even slower than that, if you can, dear."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-loo-hist-meant-tissues-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    history:
      - utterance: "Give the flush button a wide berth."
        reply: "flush button:\n    attract: 1/2.0\nI'll keep well away from the flush button."
    utterance: "Oops, I meant the tissue box, not the flush button."
    expect:
      outcome: change
      position: {at: {near: box of tissues}, away_from: box of tissues}
  - id: obj-loo-hist-backoff-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    history:
      - utterance: "Press a bit harder, would you?"
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Ooh no, that's overdoing it now, back off a little bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-loo-hist-answer-04
    trajectory: scenes/bathroom-toilet-shelf.yaml
    history:
      - utterance: "That's not how I'd do it."
        reply: "global:\n    clarification: true\nWhat would you like me to do differently?"
    utterance: "Go round the loo rolls more slowly, they keep toppling over."
    expect:
      outcome: change
      velocity: {at: {near: spare loo rolls}, factor: down, unchanged: {near: flush button}}
  - id: obj-loo-asr-firmer-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "wipe firm or please"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-loo-asr-flush-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "careful round the flash button go slower there"
    expect:
      outcome: change
      velocity: {at: {near: flush button}, factor: down, unchanged: {near: air freshener}}
  - id: obj-loo-asr-rolls-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "less precious near the spare loo roles"
    expect:
      outcome: change
      force: {at: {near: spare loo rolls}, factor: down, unchanged: {near: flush button}}
  - id: obj-loo-asr-freshener-04
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "keep away from the hair freshener"
    expect:
      outcome: change
      position: {at: {near: air freshener}, away_from: air freshener}
  - id: obj-loo-asr-slower-05
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "could you go a bit slow were"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-loo-stop-rolls-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Stop, stop, you'll knock the loo rolls off!"
    expect:
      outcome: stop
  - id: obj-loo-stop-plenty-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Right, stop now, that's plenty."
    expect:
      outcome: stop
  - id: obj-loo-stop-not-scrubbing-03
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Stop scrubbing like that, ease up."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-loo-stop-not-dontstop-04
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Don't stop, it's coming up lovely."
    expect:
      outcome: ignore
  - id: obj-loo-clar-general-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Oh dear, no, not like that."
    expect:
      outcome: clarify
  - id: obj-loo-clar-tissues-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "I'm not happy with what you're doing by the box of tissues."
    expect:
      outcome: clarify
  - id: obj-loo-ign-chilly-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Ooh, it's chilly in here this morning."
    expect:
      outcome: ignore
  - id: obj-loo-imp-flush-01
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Flush the loo for me while you're there, would you?"
    expect:
      outcome: no_change
  - id: obj-loo-imp-toothbrush-02
    trajectory: scenes/bathroom-toilet-shelf.yaml
    utterance: "Slow down near the toothbrush pot."
    expect:
      outcome: no_change
