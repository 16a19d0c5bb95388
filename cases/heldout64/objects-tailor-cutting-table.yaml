# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
- id: obj-tlr-vel-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Could you brush a touch faster? I need this table for a fitting in ten minutes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-tlr-vel-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Steady on, that's much too quick, you're flicking chalk everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-tlr-vel-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Brush at half the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: obj-tlr-vel-04
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: You can zip past the button tin, it's clean round there.
  expect:
    outcome: change
    velocity:
      at: {near: button tin}
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 17]
- id: obj-tlr-frc-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Press twice as hard, the chalk's properly ground in.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: obj-tlr-frc-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Gentler please, you'll make the cloth go bobbly.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-tlr-frc-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Lighter by the pin cushion, you keep catching the pins.
  expect:
    outcome: change
    force:
      at: {near: pin cushion}
      factor: down
      unchanged: &id001 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-tlr-pos-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Get in closer to the spools, there's lint piling up round them.
  expect:
    outcome: change
    position:
      at: {near: thread spools}
      toward: thread spools
- id: obj-tlr-pos-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Steer clear of the shears, I don't want them knocked off the edge.
  expect:
    outcome: change
    position:
      at: {near: fabric shears}
      away_from: fabric shears
- id: obj-tlr-pos-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: You're brushing right up against the iron, keep back from it.
  expect:
    outcome: change
    position:
      at: {near: steam iron}
      away_from: steam iron
- id: obj-tlr-pos-04
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Move over to the right by about two centimetres.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-tlr-pos-05
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Carry on a bit further forward, the far end's still dusty.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-tlr-pos-06
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Nudge it over to the left a smidge.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-tlr-stage-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: When you've finished and you're heading off, go slower, people walk past there.
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-tlr-stage-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Don't rush in at the start, come down onto the table nice and slow.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]
- id: obj-tlr-multi-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Faster, but lighter with it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
- id: obj-tlr-multi-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Keep well away from the pattern weights and go gentler overall.
  expect:
    outcome: change
    position:
      at: {near: pattern weights}
      away_from: pattern weights
    force: {at: all, factor: down}
- id: obj-tlr-multi-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Slow down past the tape measure and push a bit harder everywhere.
  expect:
    outcome: change
    velocity:
      at: {near: tape measure}
      factor: down
      unchanged: &id002 [3, 12, 13, 14, 15, 16, 17]
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-tlr-hist-01
  trajectory: scenes/tailor-cutting-table.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Hmm, that's a bit much, knock it back a little.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-tlr-hist-02
  trajectory: scenes/tailor-cutting-table.yaml
  history:
  - {utterance: Be gentler near the pin cushion., reply: "pin cushion:\n    force: 1/2.0\nI'll be gentler\
      \ near the pin cushion."}
  utterance: Even softer there.
  expect:
    outcome: change
    force:
      at: {near: pin cushion}
      factor: down
      unchanged: *id001
- id: obj-tlr-hist-03
  trajectory: scenes/tailor-cutting-table.yaml
  history:
  - {utterance: Stay away from the button tin., reply: "button tin:\n    attract: 1/2.0\nI'm staying away\
      \ from the button tin."}
  utterance: Other way round, I want you nearer to it.
  expect:
    outcome: change
    position:
      at: {closest: button tin, count: 1}
      toward: button tin
- id: obj-tlr-hist-04
  trajectory: scenes/tailor-cutting-table.yaml
  history:
  - {utterance: That's not right near the tape measure., reply: "global:\n    clarification: true\nWhat\
      \ would you like me to change near the tape measure?"}
  utterance: Press a bit harder there.
  expect:
    outcome: change
    force:
      at: {near: tape measure}
      factor: up
      unchanged: *id002
- id: obj-tlr-asr-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: slow down round the pink cushion
  expect:
    outcome: change
    velocity:
      at: {near: pin cushion}
      factor: down
      unchanged: *id001
- id: obj-tlr-asr-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: keep away from the fabric shares
  expect:
    outcome: change
    position:
      at: {near: fabric shears}
      away_from: fabric shears
- id: obj-tlr-asr-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: be more jen tell near the thread spools
  expect:
    outcome: change
    force:
      at: {near: thread spools}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 16, 17]
- id: obj-tlr-asr-04
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: go fast or on your way back out
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-tlr-stop-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Stop, stop, you've caught the tape measure!
  expect: &id003 {outcome: stop}
- id: obj-tlr-stop-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Lovely, that's done, stop now please.
  expect: *id003
- id: obj-tlr-stop-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Stop scraping so close to the pin cushion.
  expect:
    outcome: change
    position:
      at: {near: pin cushion}
      away_from: pin cushion
- id: obj-tlr-clar-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Nah, not like that, pet.
  expect: &id004 {outcome: clarify}
- id: obj-tlr-clar-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Something about how you're doing the shears end bothers me.
  expect: *id004
- id: obj-tlr-clar-03
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: That's not at all what I was picturing.
  expect: *id004
- id: obj-tlr-ign-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: This wool crepe was a nightmare to cut yesterday.
  expect: {outcome: ignore}
- id: obj-tlr-ign-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Oh, is that my two o'clock fitting at the door already?
  expect: &id005 {outcome: no_change}
- id: obj-tlr-imp-01
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Go carefully round the sewing machine.
  expect: *id005
- id: obj-tlr-imp-02
  trajectory: scenes/tailor-cutting-table.yaml
  utterance: Keep away from the dressmaker's dummy.
  expect: *id005
