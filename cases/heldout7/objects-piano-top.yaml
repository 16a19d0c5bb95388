# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: obj-pno-vel-01
  trajectory: scenes/piano-top.yaml
  utterance: Could you take it a touch slower across the top of the piano?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-pno-vel-02
  trajectory: scenes/piano-top.yaml
  utterance: Goodness, you're whizzing along there, love, slow right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-pno-vel-03
  trajectory: scenes/piano-top.yaml
  utterance: Go a bit slower round the metronome, it wobbles if you rush past it.
  expect:
    outcome: change
    velocity:
      at:
        near: metronome
      factor: down
      unchanged:
        near: candle holder
- id: obj-pno-vel-04
  trajectory: scenes/piano-top.yaml
  utterance: You can speed up a fair bit, this is taking ages.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-pno-frc-01
  trajectory: scenes/piano-top.yaml
  utterance: Press a little firmer, there's a sticky ring on the wood somewhere.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-pno-frc-02
  trajectory: scenes/piano-top.yaml
  utterance: Ooh, not so heavy-handed, it's a very old piano.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pno-frc-03
  trajectory: scenes/piano-top.yaml
  utterance: Lighter near the candle holder please, I don't want wax smeared everywhere.
  expect:
    outcome: change
    force:
      at:
        near: candle holder
      factor: down
      unchanged:
        near: metronome
- id: obj-pno-frc-04
  trajectory: scenes/piano-top.yaml
  utterance: Give the bit by the metronome a proper good scrub, it's grubby.
  expect:
    outcome: change
    force:
      at:
        near: metronome
      factor: up
      unchanged:
        near: candle holder
- id: obj-pno-pos-01
  trajectory: scenes/piano-top.yaml
  utterance: Get in a bit closer to the photo frame, the dust collects right by it.
  expect:
    outcome: change
    position:
      at:
        near: photo frame
      toward: photo frame
- id: obj-pno-pos-02
  trajectory: scenes/piano-top.yaml
  utterance: Keep well away from the candle holder, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at:
        near: candle holder
      away_from: candle holder
- id: obj-pno-pos-03
  trajectory: scenes/piano-top.yaml
  utterance: Could you shift over to the left a touch?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-pno-pos-04
  trajectory: scenes/piano-top.yaml
  utterance: You're missing the far edge, go a little further forward.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-pno-pos-05
  trajectory: scenes/piano-top.yaml
  utterance: Nudge it over to the right a little bit, dear.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-pno-stage-01
  trajectory: scenes/piano-top.yaml
  utterance: Come in slower when you first reach over to the piano.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      - 3
      factor: down
      unchanged: &id001
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
- id: obj-pno-stage-02
  trajectory: scenes/piano-top.yaml
  utterance: Once you're done, you can whip back out as quick as you like.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 16
      - 17
      - 18
      factor: up
      unchanged: *id001
- id: obj-pno-stage-03
  trajectory: scenes/piano-top.yaml
  utterance: On your way back out, ease off the pace a little.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 0.6
      - 0.95
      unchanged: *id001
- id: obj-pno-multi-01
  trajectory: scenes/piano-top.yaml
  utterance: Slower and a bit gentler, please, the lacquer scratches so easily.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-pno-multi-02
  trajectory: scenes/piano-top.yaml
  utterance: Press harder by the sheet music but keep clear of the candle holder.
  expect:
    outcome: change
    force:
      at:
        near: sheet music
      factor: up
    position:
      at:
        near: candle holder
      away_from: candle holder
- id: obj-pno-multi-03
  trajectory: scenes/piano-top.yaml
  utterance: Quicker overall, and shuffle a touch to the left while you're at it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: all
      direction: left
- id: obj-pno-hist-01
  trajectory: scenes/piano-top.yaml
  history:
  - utterance: Slow down a bit, would you?
    reply: "global:\n    velocity: 1/1.5\nI'm going a bit slower."
  utterance: Hmm, even slower than that, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-pno-hist-02
  trajectory: scenes/piano-top.yaml
  history:
  - utterance: Press harder near the metronome.
    reply: "metronome:\n    force: 2.0\nI'm pressing harder near the metronome."
  utterance: Actually, scrap that, put it back how it was.
  expect:
    outcome: change
    force:
      at:
        near: metronome
      factor: down
      unchanged:
        near: candle holder
- id: obj-pno-hist-03
  trajectory: scenes/piano-top.yaml
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're bearing down too hard on the wood.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pno-hist-04
  trajectory: scenes/piano-top.yaml
  history:
  - utterance: Move closer to the candle holder.
    reply: "candle holder:\n    attract: 2.0\nI'm moving closer to the candle holder."
  utterance: No, sorry, I meant the photo frame, not the candles.
  expect:
    outcome: change
    position:
      at:
        near: photo frame
      toward: photo frame
- id: obj-pno-hist-05
  trajectory: scenes/piano-top.yaml
  history:
  - utterance: Shift a little to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: Wrong way, I meant the other direction.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-pno-asr-01
  trajectory: scenes/piano-top.yaml
  utterance: slow down near the metro gnome
  expect:
    outcome: change
    velocity:
      at:
        near: metronome
      factor: down
      unchanged:
        near: candle holder
- id: obj-pno-asr-02
  trajectory: scenes/piano-top.yaml
  utterance: be more jen tell by the can dull holder
  expect:
    outcome: change
    force:
      at:
        near: candle holder
      factor: down
      unchanged:
        near: metronome
- id: obj-pno-asr-03
  trajectory: scenes/piano-top.yaml
  utterance: go a bit fast or please
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-pno-asr-04
  trajectory: scenes/piano-top.yaml
  utterance: press hard her on the she music
  expect:
    outcome: change
    force:
      at:
        near: sheet music
      factor: up
- id: obj-pno-stop-01
  trajectory: scenes/piano-top.yaml
  utterance: Stop, stop, the photo's about to topple!
  expect:
    outcome: stop
- id: obj-pno-stop-02
  trajectory: scenes/piano-top.yaml
  utterance: Oh stop, you've caught the metronome with your arm.
  expect:
    outcome: stop
- id: obj-pno-stop-03
  trajectory: scenes/piano-top.yaml
  utterance: Stop bumping into the candle holder every time you go past.
  expect:
    outcome: change
    position:
      at:
        near: candle holder
      away_from: candle holder
- id: obj-pno-stop-04
  trajectory: scenes/piano-top.yaml
  utterance: Stop leaning on it so hard, it's only a bit of dust.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pno-clar-01
  trajectory: scenes/piano-top.yaml
  utterance: Hmm, that's not how my mother used to do it.
  expect:
    outcome: clarify
- id: obj-pno-clar-02
  trajectory: scenes/piano-top.yaml
  utterance: Something's a bit off around the metronome.
  expect:
    outcome: clarify
- id: obj-pno-ign-01
  trajectory: scenes/piano-top.yaml
  utterance: My granddaughter used to play this piano every Sunday after church.
  expect:
    outcome: ignore
- id: obj-pno-ign-02
  trajectory: scenes/piano-top.yaml
  utterance: That metronome was a wedding present, you know.
  expect:
    outcome: ignore
- id: obj-pno-imp-01
  trajectory: scenes/piano-top.yaml
  utterance: Could you play me a little tune while you're up there?
  expect:
    outcome: no_change
- id: obj-pno-imp-02
  trajectory: scenes/piano-top.yaml
  utterance: Wipe the piano keys as well, they're absolutely filthy.
  expect:
    outcome: no_change
