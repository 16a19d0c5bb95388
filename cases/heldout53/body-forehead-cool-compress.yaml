# cases/heldout53: held-back set, never tune on it (see README.md)
cases:
- id: vel-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: You're whizzing that about a bit, can you slow down?
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Can you go just a hair faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Half the speed would be better, I'm feeling woozy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
- id: vel-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Take it a lot slower when you're over my left temple.
  expect:
    outcome: change
    velocity:
      at: {near: left temple}
      factor: [0.33, 0.6]
      unchanged: [1, 13]
- id: vel-fcomp-05
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: No need to dawdle, love, you can get a move on.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: frc-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Ooh, that's pressing a bit much, lighter please.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: I can hardly feel it, you can hold it on firmer than that.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Much, much softer, it's making my head pound.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Firmer over my right temple, that's where the ache is.
  expect:
    outcome: change
    force:
      at: {near: right temple}
      factor: up
- id: frc-fcomp-05
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Reduce the contact force by about twenty percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.76, 0.84]
- id: pos-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Could you pop it a little higher up on my forehead?
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: up
- id: pos-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Slide it a smidge to my left, would you.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: left
- id: pos-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Bring it down a touch so it sits just over my eyebrows.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: down
- id: pos-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: It keeps creeping down toward my eyes, keep it away from them.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      away_from: left eye
- id: pos-fcomp-05
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Right up by my hairline is where I want it.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      toward: hairline
- id: pos-fcomp-06
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Nearer my left temple, that's the side that's throbbing.
  expect:
    outcome: change
    position:
      at: {near: left temple}
      toward: left temple
- id: stage-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Could you come in slower before it touches my face?
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: stage-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: When you lift it off, you can whip it away quicker.
  expect:
    outcome: change
    velocity:
      at: [12]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: stage-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Once you're done, take it away from my face more slowly, it's so abrupt.
  expect:
    outcome: change
    velocity:
      at: [12]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: multi-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Slower and a bit lighter, it's a headache not a wrestling match.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Speed up a touch, but go softer on my right temple.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: right temple}
      factor: down
- id: multi-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Move it up a little and don't press so hard.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: up
    force: {at: all, factor: down}
- id: multi-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Gentler on my left temple, and slow the whole thing down too.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: left temple}
      factor: down
- id: hist-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  history:
  - {utterance: Go a little slower., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Ooh, a touch more.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  history:
  - {utterance: Press harder on my left temple., reply: "left temple:\n    force: 2.0\nI'm pressing harder on your left temple."}
  utterance: Hang on, can you put that back the way you had it?
  expect:
    outcome: change
    force:
      at: {near: left temple}
      factor: down
- id: hist-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  history:
  - {utterance: Shift it over to the left a bit., reply: "global:\n    shift:\n        left: 0.02\nI'm moving it a little to your left."}
  utterance: Not that way, the opposite way, pet.
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: right
- id: hist-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  history:
  - {utterance: 'Softer on my right temple, please.', reply: "right temple:\n    force: 1/2.0\nI'm being gentler on your right temple."}
  utterance: Whoops, wrong side, I meant the left.
  expect:
    outcome: change
    force:
      at: {near: left temple}
      factor: down
- id: hist-fcomp-05
  trajectory: scenes/forehead-cool-compress.yaml
  history:
  - {utterance: 'Hmm, not quite.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It feels too heavy on my head.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: go slow her please it's making me dizzy
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: bit gentle or on the left temple
  expect:
    outcome: change
    force:
      at: {near: left temple}
      factor: down
- id: asr-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: it's too near my ice
  expect:
    outcome: change
    position:
      at: {near: forehead}
      away_from: left eye
- id: asr-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: move it up on my four head a bit
  expect:
    outcome: change
    position:
      at: {near: forehead}
      direction: up
- id: stop-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Stop a sec, I'm going to sneeze.
  expect: {outcome: stop}
- id: stop-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Stop, it's dripping into my eye!
  expect: {outcome: stop}
- id: stop-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: That's enough now, please stop.
  expect: {outcome: stop}
- id: stop-fcomp-04
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Don't stop, that's lovely and cool.
  expect: {outcome: no_change}
- id: clar-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Ooh, I'm not sure I like the feel of that.
  expect: {outcome: clarify}
- id: clar-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: That feels a bit odd on my left temple.
  expect: {outcome: clarify}
- id: clar-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Nah, not like that, sweetheart.
  expect: {outcome: clarify}
- id: ign-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: My grandson's got his driving test on Friday.
  expect: {outcome: ignore}
- id: ign-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Did they say on the radio whether it's going to brighten up later?
  expect: {outcome: ignore}
- id: ign-fcomp-03
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: I used to do this for my mum when she had her migraines.
  expect: {outcome: ignore}
- id: imp-fcomp-01
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Can you make it a bit colder?
  expect: {outcome: no_change}
- id: imp-fcomp-02
  trajectory: scenes/forehead-cool-compress.yaml
  utterance: Could you do the back of my neck as well?
  expect: {outcome: no_change}
