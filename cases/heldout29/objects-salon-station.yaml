# cases/heldout29: held-back set, never tune on it (see README.md)
cases:
  - id: obj-sal-vel-01
    trajectory: scenes/salon-station.yaml
    utterance: "Could you get a move on? My next client's due in ten minutes."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-sal-vel-02
    trajectory: scenes/salon-station.yaml
    utterance: "Ooh, that's a touch quick for my liking, ease the pace off slightly."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-sal-vel-03
    trajectory: scenes/salon-station.yaml
    utterance: "Go slower round the hair dryer, the cord's trailing all over the place."
    expect:
      outcome: change
      velocity: {at: {near: hair dryer}, factor: down, unchanged: [5, 8, 10, 12, 22, 24]}
  - id: obj-sal-vel-04
    trajectory: scenes/salon-station.yaml
    utterance: "Can you go about fifty percent quicker on this one?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
  - id: obj-sal-frc-01
    trajectory: scenes/salon-station.yaml
    utterance: "There's hairspray residue all over, you'll need to scrub harder than that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-sal-frc-02
    trajectory: scenes/salon-station.yaml
    utterance: "Be really light near the hand mirror, I don't want it knocked off the counter."
    expect:
      outcome: change
      force: {at: {near: hand mirror}, factor: down, unchanged: [11, 17, 18, 21, 24]}
  - id: obj-sal-frc-03
    trajectory: scenes/salon-station.yaml
    utterance: "Blimey, you're leaning on it far too hard, take the pressure right down."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-sal-pos-01
    trajectory: scenes/salon-station.yaml
    utterance: "Get in closer to the straighteners, there's a burnt ring of product there."
    expect:
      outcome: change
      position: {at: {near: straighteners}, toward: straighteners}
  - id: obj-sal-pos-02
    trajectory: scenes/salon-station.yaml
    utterance: "Can you keep well clear of the dryer? It's still hot."
    expect:
      outcome: change
      position: {at: {near: hair dryer}, away_from: hair dryer}
  - id: obj-sal-pos-03
    trajectory: scenes/salon-station.yaml
    utterance: "Not so close to the combs, you'll have that jar over."
    expect:
      outcome: change
      position: {at: {near: jar of combs}, away_from: jar of combs}
  - id: obj-sal-pos-04
    trajectory: scenes/salon-station.yaml
    utterance: "Nudge it a little to the left, there's a strip you keep missing."
    expect:
      outcome: change
      position: {at: [6, 10, 14, 18, 22], direction: left}
  - id: obj-sal-pos-05
    trajectory: scenes/salon-station.yaml
    utterance: "Come further back towards me, the front edge is still mucky."
    expect:
      outcome: change
      position: {at: [6, 10, 14, 18, 22], direction: back}
  - id: obj-sal-pos-06
    trajectory: scenes/salon-station.yaml
    utterance: "Work nearer the styling products, there's a sticky patch right by them."
    expect:
      outcome: change
      position: {at: {near: styling products}, toward: styling products}
  - id: obj-sal-stage-01
    trajectory: scenes/salon-station.yaml
    utterance: "Take your time on the way back over, there's no rush once you've finished."
    expect:
      outcome: change
      velocity: {at: [25, 26], factor: down, unchanged: [8, 12, 14, 18]}
  - id: obj-sal-stage-02
    trajectory: scenes/salon-station.yaml
    utterance: "You can come in a lot quicker before you start wiping."
    expect:
      outcome: change
      velocity: {at: [2, 3], factor: [1.8, 3.0], unchanged: [8, 12, 16, 20]}
  - id: obj-sal-multi-01
    trajectory: scenes/salon-station.yaml
    utterance: "Slower and a bit gentler, please, this counter's got a veneer that chips."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: obj-sal-multi-02
    trajectory: scenes/salon-station.yaml
    utterance: "Speed up overall, but go easy on the pressure by the spray bottle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: spray bottle}, factor: down, unchanged: [5, 10, 17, 24]}
  - id: obj-sal-multi-03
    trajectory: scenes/salon-station.yaml
    utterance: "Steer clear of the straighteners and press a little firmer everywhere else."
    expect:
      outcome: change
      force: {at: [10, 12, 20, 24], factor: [1.05, 1.6]}
      position: {at: {near: straighteners}, away_from: straighteners}
  - id: obj-sal-hist-01
    trajectory: scenes/salon-station.yaml
    history:
      - utterance: "Slow down by the jar of combs."
        reply: "jar of combs:\n    velocity: 1/2.0\nI'll slow down near the jar of combs."
    utterance: "A little more than that, if you can."
    expect:
      outcome: change
      velocity: {at: {near: jar of combs}, factor: down, unchanged: [5, 8, 14, 17]}
  - id: obj-sal-hist-02
    trajectory: scenes/salon-station.yaml
    history:
      - utterance: "Press harder, there's dried gel everywhere."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Actually no, put the pressure back how it was."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.6]}
  - id: obj-sal-hist-03
    trajectory: scenes/salon-station.yaml
    history:
      - utterance: "Move a touch to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
    utterance: "Wrong way, love, the other direction."
    expect:
      outcome: change
      position: {at: [6, 10, 14, 18, 22], direction: right}
  - id: obj-sal-hist-04
    trajectory: scenes/salon-station.yaml
    history:
      - utterance: "Something's not right over by the hand mirror."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the hand mirror?"
    utterance: "Just don't bang into it, give it a wider berth."
    expect:
      outcome: change
      position: {at: {near: hand mirror}, away_from: hand mirror}
  - id: obj-sal-asr-01
    trajectory: scenes/salon-station.yaml
    utterance: "go slow were near the spray bottled"
    expect:
      outcome: change
      velocity: {at: {near: spray bottle}, factor: down, unchanged: [5, 10, 17, 24]}
  - id: obj-sal-asr-02
    trajectory: scenes/salon-station.yaml
    utterance: "a bit more jen tell by the straight nurse please"
    expect:
      outcome: change
      force: {at: {near: straighteners}, factor: down, unchanged: [10, 12, 18, 21, 24]}
  - id: obj-sal-asr-03
    trajectory: scenes/salon-station.yaml
    utterance: "you can go fast or around the air dryer"
    expect:
      outcome: change
      velocity: {at: {near: hair dryer}, factor: up, unchanged: [5, 8, 10, 12, 22, 24]}
  - id: obj-sal-asr-04
    trajectory: scenes/salon-station.yaml
    utterance: "keep a way from the jar of comes its wobbly"
    expect:
      outcome: change
      position: {at: {near: jar of combs}, away_from: jar of combs}
  - id: obj-sal-stop-01
    trajectory: scenes/salon-station.yaml
    utterance: "Stop, stop, my client's just walked in."
    expect:
      outcome: stop
  - id: obj-sal-stop-02
    trajectory: scenes/salon-station.yaml
    utterance: "Please stop now, I need to grab the dryer off there."
    expect:
      outcome: stop
  - id: obj-sal-stop-03
    trajectory: scenes/salon-station.yaml
    utterance: "Stop crawling past the styling products like that."
    expect:
      outcome: change
      velocity: {at: {near: styling products}, factor: up, unchanged: [5, 14, 17, 21]}
  - id: obj-sal-clar-01
    trajectory: scenes/salon-station.yaml
    utterance: "Hmm, no, that's not how I'd have done it at all."
    expect:
      outcome: clarify
  - id: obj-sal-clar-02
    trajectory: scenes/salon-station.yaml
    utterance: "Something's bothering me about what you're doing by the spray bottle."
    expect:
      outcome: clarify
  - id: obj-sal-clar-03
    trajectory: scenes/salon-station.yaml
    utterance: "Ugh, I don't know, the station just doesn't look right."
    expect:
      outcome: clarify
  - id: obj-sal-ign-01
    trajectory: scenes/salon-station.yaml
    utterance: "My half two cancelled again, that's the third time this month."
    expect:
      outcome: ignore
  - id: obj-sal-ign-02
    trajectory: scenes/salon-station.yaml
    utterance: "Did you see the new colour chart the rep dropped off?"
    expect:
      outcome: ignore
  - id: obj-sal-imp-01
    trajectory: scenes/salon-station.yaml
    utterance: "Give the basin a quick wipe as well while you're at it."
    expect:
      outcome: no_change
  - id: obj-sal-imp-02
    trajectory: scenes/salon-station.yaml
    utterance: "Go gentler around the clippers, they're brand new."
    expect:
      outcome: no_change
