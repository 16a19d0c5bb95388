# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
- id: obj-rly-vel-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Could you go a wee bit slower? I don't want any of the little figures knocked over."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-rly-vel-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "You're crawling along there, you can speed it up a good deal."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-rly-vel-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Take your time going past the signal box, it's only held on with a dab of glue."
  expect:
    outcome: change
    velocity:
      at: {near: signal box}
      factor: down
      unchanged: {near: engine shed}
- id: obj-rly-vel-04
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "No need to dawdle by the crossing, there's nothing fragile there."
  expect:
    outcome: change
    velocity:
      at: {near: level crossing}
      factor: up
      unchanged: {near: water tower}
- id: obj-rly-frc-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Lighter with the brush, you'll flatten all the grass."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-rly-frc-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Press a touch firmer round the platform, the dust is really ground in there."
  expect:
    outcome: change
    force:
      at: {near: station platform}
      factor: [1.03, 1.6]
      unchanged: {near: church}
- id: obj-rly-frc-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Much softer on the water tower, please, the little ladder snaps off if you look at it."
  expect:
    outcome: change
    force:
      at: {near: water tower}
      factor: down
      unchanged: {near: level crossing}
- id: obj-rly-pos-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Get in a bit closer to the tunnel, there's cobwebs right by the entrance."
  expect:
    outcome: change
    position:
      at: {near: tunnel}
      toward: tunnel
- id: obj-rly-pos-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Keep well clear of the church, the steeple's come loose."
  expect:
    outcome: change
    position:
      at: {near: church}
      away_from: church
- id: obj-rly-pos-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Shift over to the left a little, you're missing the edge of the board."
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-rly-pos-04
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Can you reach a bit further forward? The far side's still dusty."
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-rly-pos-05
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Hold it a fraction higher, you're catching the rails."
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-rly-pos-06
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Nudge it a couple of centimetres to the right."
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rly-stage-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "When you've finished and you're heading back, you can whizz along."
  expect:
    outcome: change
    velocity:
      at: [17, 18]
      factor: up
      unchanged: {near: signal box}
- id: obj-rly-stage-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Ease off the speed a bit on the way in, you came at it like an express."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: [0.55, 0.95]
      unchanged: {near: engine shed}
- id: obj-rly-multi-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Slower and gentler by the church, please."
  expect:
    outcome: change
    velocity:
      at: {near: church}
      factor: down
      unchanged: {near: engine shed}
    force:
      at: {near: church}
      factor: down
      unchanged: {near: engine shed}
- id: obj-rly-multi-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Speed up in general, but don't press as hard on the signal box."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: signal box}
      factor: down
      unchanged: {near: station platform}
- id: obj-rly-multi-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Come back towards me a bit and go a little quicker."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position: {at: all, direction: back}
- id: obj-rly-hist-01
  trajectory: scenes/model-railway-dusting.yaml
  history:
  - utterance: "Go a bit slower past the tunnel."
    reply: "tunnel:\n    velocity: 1/1.5\nI'll go a bit slower by the tunnel."
  utterance: "Even slower than that, actually."
  expect:
    outcome: change
    velocity:
      at: {near: tunnel}
      factor: down
      unchanged: {near: engine shed}
- id: obj-rly-hist-02
  trajectory: scenes/model-railway-dusting.yaml
  history:
  - utterance: "Shift a bit to the left."
    reply: "global:\n    shift:\n        left: 0.02\nI'll move a bit to the left."
  utterance: "Oops, wrong way, I meant the other direction."
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-rly-hist-03
  trajectory: scenes/model-railway-dusting.yaml
  history:
  - utterance: "Press harder near the station platform."
    reply: "station platform:\n    force: 2.0\nI'll press harder near the station platform."
  utterance: "Sorry, not the platform, I meant the level crossing."
  expect:
    outcome: change
    force:
      at: {near: level crossing}
      factor: up
- id: obj-rly-hist-04
  trajectory: scenes/model-railway-dusting.yaml
  history:
  - utterance: "Hmm, that's not how I'd do the water tower."
    reply: "global:\n    clarification: true\nWhat would you like me to change around the water tower?"
  utterance: "Just don't scrub at it so hard."
  expect:
    outcome: change
    force:
      at: {near: water tower}
      factor: down
- id: obj-rly-asr-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "slow down near the single box"
  expect:
    outcome: change
    velocity:
      at: {near: signal box}
      factor: down
      unchanged: {near: level crossing}
- id: obj-rly-asr-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "press gent lee near the engine said"
  expect:
    outcome: change
    force:
      at: {near: engine shed}
      factor: down
      unchanged: {near: church}
- id: obj-rly-asr-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "could you go fast or past the water tower"
  expect:
    outcome: change
    velocity:
      at: {near: water tower}
      factor: up
      unchanged: {near: level crossing}
- id: obj-rly-asr-04
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "keep a way from the tunnel and"
  expect:
    outcome: change
    position:
      at: {near: tunnel}
      away_from: tunnel
- id: obj-rly-stop-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Stop, stop, the cat's jumped up on the layout!"
  expect: {outcome: stop}
- id: obj-rly-stop-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Okay, that's enough now, stop please."
  expect: {outcome: stop}
- id: obj-rly-stop-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Stop scraping so hard along the station platform."
  expect:
    outcome: change
    force:
      at: {near: station platform}
      factor: down
      unchanged: {near: church}
- id: obj-rly-clar-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Hmm, I'm not at all sure about the way you're doing that."
  expect: {outcome: clarify}
- id: obj-rly-clar-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Something about the signal box end isn't right."
  expect: {outcome: clarify}
- id: obj-rly-clar-03
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Oh dear, no, that's not what I had in mind at all."
  expect: {outcome: clarify}
- id: obj-rly-ign-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "I built that engine shed myself from a kit, back in nineteen eighty-four."
  expect: {outcome: ignore}
- id: obj-rly-ign-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Is it nearly time for a cup of tea, do you think?"
  expect: {outcome: no_change}
- id: obj-rly-imp-01
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Give the viaduct a proper going over while you're at it."
  expect: {outcome: no_change}
- id: obj-rly-imp-02
  trajectory: scenes/model-railway-dusting.yaml
  utterance: "Can you run the little steam engine round the track for me?"
  expect: {outcome: no_change}
