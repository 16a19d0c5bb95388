# cases/heldout63: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Scratch speed is too low. Triple it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.3, 3.0]
  note: voice RAJ
- id: vel-scr-02
  trajectory: scratching
  utterance: Steady on, slow it right down, you're going like the clappers.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: voice MAG
- id: vel-scr-03
  trajectory: scratching
  utterance: I wonder if it could be, um, just the tiniest bit faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: voice PRI
- id: vel-scr-04
  trajectory: scratching
  utterance: Honestly, you could pick up the pace, sweetie, you're slower than my husband on a Sunday drive.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice BEV
- id: frc-scr-01
  trajectory: scratching
  utterance: Press a bit harder, she says she can barely feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: voice TOM
- id: frc-scr-02
  trajectory: scratching
  utterance: Reduce normal force by 25 percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.72, 0.78]
  note: voice RAJ
- id: frc-scr-03
  trajectory: scratching
  utterance: Is it meant to dig in quite this much? I'd rather it were softer, if that's okay.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: voice PRI
- id: pos-scr-01
  trajectory: scratching
  utterance: Higher up, pet, the itch is nearer me elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: voice MAG
- id: pos-scr-02
  trajectory: scratching
  utterance: You keep catching right on my wrist bone, honey, can you scoot away from it a little?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: voice BEV
- id: pos-scr-03
  trajectory: scratching
  utterance: Can you move up towards the top of her forearm, closer to the elbow?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: voice TOM
- id: stage-scr-01
  trajectory: scratching
  utterance: The bit where you're coming over to me takes forever, can you hurry that part up?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: voice BEV
- id: stage-scr-02
  trajectory: scratching
  utterance: Perhaps on the way back you could go, um, a little slower? It makes me a bit nervous.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: [0.6, 0.95]
      unchanged: *id001
  note: voice PRI
- id: multi-scr-01
  trajectory: scratching
  utterance: Velocity down 50 percent, force up 50 percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force:
      at: all
      factor: [1.45, 1.55]
  note: voice RAJ
- id: multi-scr-02
  trajectory: scratching
  utterance: Go on, scratch harder, and higher up an' all, it's right under me elbow.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
    position:
      at: {near: left wrist}
      toward: left elbow
  note: voice MAG
- id: hist-scr-01
  trajectory: scratching
  history:
  - {utterance: Scratch a bit faster., reply: "global:\n    velocity: 1.5\nI'm scratching a bit faster."}
  utterance: That's too quick for her now, put it back.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.85]
  note: voice TOM
- id: hist-scr-02
  trajectory: scratching
  history:
  - {utterance: Move up toward my elbow., reply: "left elbow:\n    attract: 2.0\nI'm moving up toward your elbow."}
  utterance: Little further still, you're nearly there!
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
  note: voice BEV
- id: hist-scr-03
  trajectory: scratching
  history:
  - {utterance: 'Ugh, not like that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Oh, well, I suppose... it's just a little bit too hard?
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: voice PRI
- id: hist-scr-04
  trajectory: scratching
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Repeat last adjustment.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: voice RAJ
- id: asr-scr-01
  trajectory: scratching
  utterance: hire up my arm near the elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: voice WAL
- id: asr-scr-02
  trajectory: scratching
  utterance: your two rough on my wrist bone
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: voice WAL
- id: asr-scr-03
  trajectory: scratching
  utterance: go a bit quick her now
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: voice WAL
- id: stop-scr-01
  trajectory: scratching
  utterance: Ooh, stop it, stop it now, love.
  expect: {outcome: stop}
  note: voice MAG
- id: stop-scr-02
  trajectory: scratching
  utterance: Stop. I need to reseat the force sensor.
  expect: {outcome: stop}
  note: voice RAJ
- id: stop-scr-03
  trajectory: scratching
  utterance: Oh, don't stop, that's the spot! Just press a smidge harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: voice BEV
- id: clar-scr-01
  trajectory: scratching
  utterance: She's screwing her face up, I don't think she's happy with that.
  expect: {outcome: clarify}
  note: voice TOM
- id: clar-scr-02
  trajectory: scratching
  utterance: Hmm. That's... not quite it, is it.
  expect: {outcome: clarify}
  note: voice PRI
- id: ign-scr-01
  trajectory: scratching
  utterance: Our Jack's got his driving test Thursday, bless him.
  expect: {outcome: ignore}
  note: voice MAG
- id: ign-scr-02
  trajectory: scratching
  utterance: Can someone check the logger's still recording?
  expect: {outcome: ignore}
  note: voice RAJ
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you give my ankle a scratch too? It's been itching all morning.
  expect: {outcome: no_change}
  note: voice BEV
