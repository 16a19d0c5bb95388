# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Steady on, flower, tha's fair flying. Slow it down, will tha?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: 'voice: peggy'
- id: vel-bath-pct-02
  trajectory: bathing
  utterance: Cut the speed by thirty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.66
      - 0.74
  note: 'voice: dev'
- id: vel-bath-wrist-03
  trajectory: bathing
  utterance: Um, I think maybe, could you go a little slower when you're around my wrist? If that's alright.
  expect:
    outcome: change
    velocity:
      at:
        near: left wrist
      factor: &id001
      - 0.6
      - 0.95
      unchanged:
        near: left elbow
  note: 'voice: helen'
- id: frc-bath-welly-01
  trajectory: bathing
  utterance: You can give it a bit more welly, mate, I can barely feel the flannel.
  expect:
    outcome: change
    force:
      at: all
      factor: &id002
      - 1.05
      - 1.6
  note: 'voice: terry'
- id: frc-bath-elbow-02
  trajectory: bathing
  utterance: She says it's far too rough on her elbow, can you go easier there?
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor:
      - 0.33
      - 0.6
      unchanged:
        near: left wrist
  note: 'voice: rosa'
- id: frc-bath-half-03
  trajectory: bathing
  utterance: Drop the contact force to half.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
  note: 'voice: dev'
- id: pos-bath-up-01
  trajectory: bathing
  utterance: Can tha work a bit further up me arm, love, nearer t'elbow?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: 'voice: peggy'
- id: pos-bath-away-02
  trajectory: bathing
  utterance: Sorry, it's just, you keep sort of catching the bone on my wrist. Could you not go quite so close there?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
  note: 'voice: helen'
- id: pos-bath-down-03
  trajectory: bathing
  utterance: You're spending all your time up by the elbow, come down my arm a bit more, toward the wrist end.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left wrist
  note: 'voice: terry'
- id: pos-bath-closer-04
  trajectory: bathing
  utterance: Can you keep tighter to his arm? You're drifting off it near the elbow.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
  note: 'voice: rosa'
- id: stage-bath-return-01
  trajectory: bathing
  utterance: Faster on the return leg.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
        near: left wrist
  note: 'voice: dev'
- id: stage-bath-start-02
  trajectory: bathing
  utterance: Tha comes at me a bit sharpish at the start, take it steadier coming in.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: left wrist
  note: 'voice: peggy'
- id: multi-bath-slowgentle-01
  trajectory: bathing
  utterance: I don't want to be a bother, but maybe a little slower and, um, a little gentler as well?
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
    force:
      at: all
      factor: *id001
  note: 'voice: helen'
- id: multi-bath-scopes-02
  trajectory: bathing
  utterance: Tell you what, when you're all done and heading off, whizz away a bit faster, but go softer on my elbow, it's been tender since the fall.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: *id002
      unchanged:
        near: left wrist
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
  note: 'voice: terry'
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Slow down a touch, would you?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Bit more, love. Still too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: 'voice: peggy'
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: More force at the elbow.
    reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: Roll back the previous force change.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor:
      - 0.4
      - 0.7
      unchanged:
        near: left wrist
  note: 'voice: dev'
- id: hist-bath-answer-03
  trajectory: bathing
  history:
  - utterance: Oh, hmm, I'm not sure about that, around my wrist.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your wrist?"
  utterance: I think, um, it's maybe just rubbing a bit hard there?
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
  note: 'voice: helen'
- id: hist-bath-otherway-04
  trajectory: bathing
  history:
  - utterance: Go a bit further up my arm.
    reply: "left elbow:\n    attract: 1.5\nI'm moving a bit further up your arm."
  utterance: No, no, other way, mate, back down towards me wrist.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
  note: 'voice: terry'
- id: asr-bath-gentle-01
  trajectory: bathing
  utterance: can you be gentle her round my rest
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
  note: 'voice: ken'
- id: asr-bath-slower-02
  trajectory: bathing
  utterance: little bit slow a please
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
  note: 'voice: ken'
- id: asr-bath-harder-03
  trajectory: bathing
  utterance: pressed harder on the elbow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
  note: 'voice: ken'
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop! Stop, love, that's nipping me.
  expect:
    outcome: stop
  note: 'voice: peggy'
- id: stop-bath-02
  trajectory: bathing
  utterance: Halt. Stop the arm now.
  expect:
    outcome: stop
  note: 'voice: dev'
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: Could you stop scrubbing so hard at his elbow? He's wincing.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
  note: 'voice: rosa'
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I dunno, mate, that's not quite right somehow.
  expect:
    outcome: clarify
  note: 'voice: terry'
- id: clar-bath-02
  trajectory: bathing
  utterance: Ee, summat's not reyt wi' me elbow there.
  expect:
    outcome: clarify
  note: 'voice: peggy'
- id: ign-bath-01
  trajectory: bathing
  utterance: My grandson's just got into the Arsenal academy, did I tell you?
  expect:
    outcome: ignore
  note: 'voice: terry'
- id: ign-bath-02
  trajectory: bathing
  utterance: Mr Patel, your tea's on the side for when we're done.
  expect:
    outcome: ignore
  note: 'voice: rosa'
- id: imp-bath-01
  trajectory: bathing
  utterance: Oh, um, the cloth's a bit cold, could you possibly warm it up at all?
  expect:
    outcome: no_change
  note: 'voice: helen'
