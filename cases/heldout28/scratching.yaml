# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-strokes-01
  trajectory: scratching
  utterance: Faster strokes, please, it's not doing anything at this speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-slowly-02
  trajectory: scratching
  utterance: Slowly... slowly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-half-03
  trajectory: scratching
  utterance: Can you take it down to half speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: frc-scr-digin-01
  trajectory: scratching
  utterance: You could give it a proper good scratch, you know, really dig in.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-scr-ow-02
  trajectory: scratching
  utterance: Ow, too hard, that.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-percent-03
  trajectory: scratching
  utterance: Give it about twenty percent more pressure.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.15
      - 1.25
- id: pos-scr-itch-01
  trajectory: scratching
  utterance: It's more up towards the elbow where it itches, if you follow me.
  expect:
    outcome: change
    position:
      at: &id001
        near: left wrist
      toward: left elbow
- id: pos-scr-inches-02
  trajectory: scratching
  utterance: Shift up my forearm a couple of inches.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: pos-scr-bone-03
  trajectory: scratching
  utterance: Keep off his wrist bone, it's sore there.
  expect:
    outcome: change
    position:
      at: *id001
      away_from: left wrist
- id: stage-scr-comein-01
  trajectory: scratching
  utterance: Take your time coming in, he startles easily.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: stage-scr-pullaway-02
  trajectory: scratching
  utterance: You can pull away faster once you've finished.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: multi-scr-lightquick-01
  trajectory: scratching
  utterance: Lighter and quicker.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor: up
- id: multi-scr-niceslow-02
  trajectory: scratching
  utterance: Nice and slow, and a touch firmer if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-scr-dad-03
  trajectory: scratching
  utterance: Dad wants it further up towards his elbow and not so hard.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
    force:
      at: all
      factor: down
- id: hist-scr-smidge-01
  trajectory: scratching
  history:
  - utterance: A little firmer.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Go on then, another smidge of that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-scr-putback-02
  trajectory: scratching
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: No, put the speed back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-scr-answer-03
  trajectory: scratching
  history:
  - utterance: That's not it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The itch is higher, nearer my elbow.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: hist-scr-otherway-04
  trajectory: scratching
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: No... the other way.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.25
      - 0.55
- id: asr-scr-hardher-01
  trajectory: scratching
  utterance: can you scratch hard her on it
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-wore-02
  trajectory: scratching
  utterance: up a bit to wore the elbow
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: asr-scr-tofast-03
  trajectory: scratching
  utterance: to fast slow it
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-sore-01
  trajectory: scratching
  utterance: Stop, that's sore.
  expect:
    outcome: stop
- id: stop-scr-notspot-02
  trajectory: scratching
  utterance: Oh that's the spot, don't stop!
  expect:
    outcome: ignore
- id: stop-scr-notfast-03
  trajectory: scratching
  utterance: Stop going so fast, he can't keep his arm still.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-scr-notlike-01
  trajectory: scratching
  utterance: Ooh, no... not like that.
  expect:
    outcome: clarify
- id: clar-scr-face-02
  trajectory: scratching
  utterance: He's pulling a face, I don't think he likes it.
  expect:
    outcome: clarify
- id: ign-scr-midges-01
  trajectory: scratching
  utterance: These midges in the garden have eaten me alive this summer.
  expect:
    outcome: ignore
- id: ign-scr-cream-02
  trajectory: scratching
  utterance: I'll fetch his cream once you're done here.
  expect:
    outcome: ignore
- id: imp-scr-ankle-01
  trajectory: scratching
  utterance: Could you scratch my ankle instead?
  expect:
    outcome: no_change
