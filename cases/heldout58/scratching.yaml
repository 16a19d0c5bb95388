# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Dude, you're scratching like a snail, go a whole lot faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-scr-02
  trajectory: scratching
  utterance: Um, could it perhaps go a touch slower? If that's alright.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-scr-03
  trajectory: scratching
  utterance: Double the scratch rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: frc-scr-01
  trajectory: scratching
  utterance: Ooh, that's not touching it. Dig in a bit harder, love.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-02
  trajectory: scratching
  utterance: He says it's too rough, you're making his skin go red.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-03
  trajectory: scratching
  utterance: Seriously, you can scratch way harder than that, it's driving me nuts.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: pos-scr-01
  trajectory: scratching
  utterance: It's really more up my arm, like toward the elbow, could you move up there?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: Perhaps not quite so close to the wrist bone, if you don't mind?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-03
  trajectory: scratching
  utterance: Nay, it's lower down than that, love, right on me wrist.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: pos-scr-04
  trajectory: scratching
  utterance: Shift up the forearm about two inches.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stage-scr-01
  trajectory: scratching
  utterance: When you pull away at the end, go slower, the jerk makes him flinch.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-02
  trajectory: scratching
  utterance: You can come in a bit sharpish at the start, there's no need to creep up on me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: Increase both speed and force.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: Could you slow down just a little and, um, move up nearer the elbow?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-01
  trajectory: scratching
  history:
  - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
  utterance: Ooh, yes, just a bit more than that, love.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.1]
- id: hist-scr-02
  trajectory: scratching
  history:
  - {utterance: Move up toward my elbow a bit., reply: "left elbow:\n    attract: 1.5\nI'm moving a bit toward your\
      \ elbow."}
  utterance: Yeah, further, keep going.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-03
  trajectory: scratching
  history:
  - {utterance: Go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down."}
  utterance: Wrong way round. I wanted it faster.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: hist-scr-04
  trajectory: scratching
  history:
  - {utterance: 'Hmm, not there.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Higher up, she says, more toward the elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-01
  trajectory: scratching
  utterance: scratch fast or
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-scr-02
  trajectory: scratching
  utterance: can you go hire up my arm its not there
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-03
  trajectory: scratching
  utterance: ow not sore hard
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-scr-01
  trajectory: scratching
  utterance: Whoa, whoa, stop, stop, stop!
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: Right, stop. That's sorted the itch.
  expect: {outcome: stop}
- id: stop-scr-03
  trajectory: scratching
  utterance: Stop dawdling about, love, get a move on.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: clar-scr-01
  trajectory: scratching
  utterance: Nah, that's not it, not like that.
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: It feels a little bit odd around my wrist, I think?
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: He used to have a cat that sat on his arm just like this.
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: Eeh, that's grand, that is. Ta very much.
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: Can you do my back after? It's itching like mad between my shoulder blades.
  expect: {outcome: no_change}
