# cases/heldout63: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Ee, you're going at it like a bull at a gate, love. Slow yourself down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: voice MAG
- id: vel-bath-02
  trajectory: bathing
  utterance: Wiping speed plus fifty percent, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
  note: voice RAJ
- id: vel-bath-03
  trajectory: bathing
  utterance: He's starting to get cold sat here, could you get through it a bit quicker?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: voice TOM
- id: vel-bath-04
  trajectory: bathing
  utterance: Um, would it be possible to maybe take it slower just around the elbow? I don't know, it's probably silly.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: voice PRI
- id: frc-bath-01
  trajectory: bathing
  utterance: Oh honey, you can really bear down, I've got skin like an old saddle, don't be shy about it.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: voice BEV
- id: frc-bath-02
  trajectory: bathing
  utterance: That's a bit rough on me wrist, pet.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: voice MAG
- id: frc-bath-03
  trajectory: bathing
  utterance: Contact force down to a third of what it is.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.3, 0.37]
  note: voice RAJ
- id: pos-bath-01
  trajectory: bathing
  utterance: Keep it off his elbow if you can, it's still sore from when he fell.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
  note: voice TOM
- id: pos-bath-02
  trajectory: bathing
  utterance: Could you, sort of, work a little further up? Past the elbow, towards the shoulder, I mean.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: voice PRI
- id: pos-bath-03
  trajectory: bathing
  utterance: You keep missing the knobbly bit of my wrist, come in closer there, would you?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: voice BEV
- id: stage-bath-01
  trajectory: bathing
  utterance: Approach phase is too slow. Double it.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.8, 2.2]
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: voice RAJ
- id: stage-bath-02
  trajectory: bathing
  utterance: When you've done and you're going off, you can shift a bit sharpish, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
  note: voice MAG
- id: multi-bath-01
  trajectory: bathing
  utterance: Slow down a touch and ease up on the pressure, you're scrubbing me like a burnt casserole dish.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force: {at: all, factor: down}
  note: voice BEV
- id: multi-bath-02
  trajectory: bathing
  utterance: Speed up overall. Halve force at the wrist.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left wrist}
      factor: [0.4, 0.6]
      unchanged: {near: left elbow}
  note: voice RAJ
- id: hist-bath-01
  trajectory: bathing
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Nay, that's too much now, put it back how it were.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.8]
  note: voice MAG
- id: hist-bath-02
  trajectory: bathing
  history:
  - {utterance: Go slower near my elbow., reply: "left elbow:\n    velocity: 1/2.0\nI'll go slower near your elbow."}
  utterance: Hmm, maybe a bit more, actually? If that's alright.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: voice PRI
- id: hist-bath-03
  trajectory: bathing
  history:
  - {utterance: 'Ooh, I don''t like that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's too heavy-handed for him, that's what.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: voice TOM
- id: hist-bath-04
  trajectory: bathing
  history:
  - {utterance: 'Gentler at my wrist, please.', reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."}
  utterance: No no, sorry, I meant my elbow! The wrist was fine the way it was.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: voice BEV
- id: asr-bath-01
  trajectory: bathing
  utterance: go a little slow or please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: voice WAL
- id: asr-bath-02
  trajectory: bathing
  utterance: could you be more gentle on my rest
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: voice WAL
- id: asr-bath-03
  trajectory: bathing
  utterance: press hard her on the el bow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: voice WAL
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, he's had enough.
  expect: {outcome: stop}
  note: voice TOM
- id: stop-bath-02
  trajectory: bathing
  utterance: Oh, sorry, could you please stop for a moment?
  expect: {outcome: stop}
  note: voice PRI
- id: stop-bath-03
  trajectory: bathing
  utterance: You can stop dragging it along so slow, love, I've not got all day.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice MAG
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, that's a funny feeling. I'm not so sure about that.
  expect: {outcome: clarify}
  note: voice BEV
- id: clar-bath-02
  trajectory: bathing
  utterance: Summat's not right wi' me elbow.
  expect: {outcome: clarify}
  note: voice MAG
- id: ign-bath-01
  trajectory: bathing
  utterance: My granddaughter's coming Sunday, she's bringing the new baby, I can't wait.
  expect: {outcome: ignore}
  note: voice BEV
- id: ign-bath-02
  trajectory: bathing
  utterance: Dad, d'you fancy the snooker on after your wash?
  expect: {outcome: ignore}
  note: voice TOM
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you do my knees too while you're at it? They're awful dry.
  expect: {outcome: no_change}
  note: voice BEV
