# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-gentle-pace-01
  trajectory: bathing
  utterance: Steady on, love, you're rushing me. Slow it down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: PEG'
- id: vel-bath-percent-02
  trajectory: bathing
  utterance: Twenty percent more speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: 'voice: TOM'
- id: vel-bath-elbow-hedge-03
  trajectory: bathing
  utterance: Um, I think maybe you could go a little slower when you're round my elbow? If that's alright.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.55, 0.95]
      unchanged: {near: left wrist}
  note: 'voice: GER'
- id: frc-bath-carer-arm-01
  trajectory: bathing
  utterance: She's saying you're pressing too hard on her arm, can you ease off?
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: AIS'
- id: frc-bath-welly-02
  trajectory: bathing
  utterance: Tha can give it a bit more welly, I'm not made of glass.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: PEG'
- id: frc-bath-halve-wrist-03
  trajectory: bathing
  utterance: Halve the force at the wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [0.45, 0.62]
      unchanged: {near: left elbow}
  note: 'voice: TOM'
- id: frc-bath-bony-elbow-04
  trajectory: bathing
  utterance: Ooh, that's kinda scratchy right on the bony bit of my elbow, could you be gentler there?
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: DON'
- id: pos-bath-off-wrist-01
  trajectory: bathing
  utterance: I'm not sure, but it feels like you're, um, a bit too close to my wrist? Maybe back off it a touch?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: GER'
- id: pos-bath-crook-elbow-02
  trajectory: bathing
  utterance: You keep missing the crook of my elbow, honey, can you get in closer to it?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
  note: 'voice: DON'
- id: pos-bath-above-elbow-03
  trajectory: bathing
  utterance: When tha gets to me elbow, carry on a bit further up, above it like.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: 'voice: PEG'
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: Dad gets nervous when it first comes at him, could you come in slower at the start?
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: 'voice: AIS'
- id: stage-bath-retreat-02
  trajectory: bathing
  utterance: Faster on the retreat once you've finished the last stroke.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
  note: 'voice: TOM'
- id: multi-bath-fast-light-01
  trajectory: bathing
  utterance: Okay so could you go quite a bit faster but, like, way lighter on the pressure? It's kind of a lot.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [0.3, 0.6]
  note: 'voice: DON'
- id: multi-bath-slow-soft-elbow-02
  trajectory: bathing
  utterance: Maybe slow down a little overall, and, er, could you be a bit softer on the elbow? Sorry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: GER'
- id: hist-bath-same-again-01
  trajectory: bathing
  history:
  - {utterance: Force up., reply: "global:\n    force: 2.0\nI'm pressing twice as hard."}
  utterance: Same again, please.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: TOM'
- id: hist-bath-meant-elbow-02
  trajectory: bathing
  history:
  - {utterance: 'Gently at the wrist, love.', reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."}
  utterance: Nay, not there, I meant me elbow.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: 'voice: PEG'
- id: hist-bath-undo-speed-03
  trajectory: bathing
  history:
  - {utterance: 'Could you go a bit faster for her?', reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: Actually no, she says that's worse, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.8]
  note: 'voice: AIS'
- id: hist-bath-answer-rough-04
  trajectory: bathing
  history:
  - {utterance: 'Hmm, that''s weird.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Oh, it's just too rough, that's all.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: DON'
- id: asr-bath-slow-risk-01
  trajectory: bathing
  utterance: go slow were near my risk
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: ASR'
- id: asr-bath-hard-or-elbow-02
  trajectory: bathing
  utterance: could you press hard are at my elbow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: 'voice: ASR'
- id: asr-bath-jen-tell-03
  trajectory: bathing
  utterance: be more jen tell its to rough
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: ASR'
- id: stop-bath-nipping-01
  trajectory: bathing
  utterance: Ey, stop, stop, that's nipping!
  expect: {outcome: stop}
  note: 'voice: PEG'
- id: stop-bath-had-enough-02
  trajectory: bathing
  utterance: Can you stop now please, she's had enough.
  expect: {outcome: stop}
  note: 'voice: AIS'
- id: stop-bath-not-pressing-03
  trajectory: bathing
  utterance: Could you maybe stop pressing quite so hard on my wrist?
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: GER'
- id: clar-bath-not-quite-01
  trajectory: bathing
  utterance: Hmm, I don't know, that's just... not quite it.
  expect: {outcome: clarify}
  note: 'voice: GER'
- id: clar-bath-elbow-off-02
  trajectory: bathing
  utterance: Ooh, something about my elbow feels kinda off.
  expect: {outcome: clarify}
  note: 'voice: DON'
- id: ign-bath-phoenix-01
  trajectory: bathing
  utterance: You know, my sister Carol would never believe I let a robot do this.
  expect: {outcome: ignore}
  note: 'voice: DON'
- id: ign-bath-teeming-02
  trajectory: bathing
  utterance: Eh, it's fair teeming down out there today.
  expect: {outcome: ignore}
  note: 'voice: PEG'
- id: imp-bath-feet-01
  trajectory: bathing
  utterance: When you've done that, can you wash her feet as well?
  expect: {outcome: no_change}
  note: 'voice: AIS'
