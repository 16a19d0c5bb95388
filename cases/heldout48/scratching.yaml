# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: Honestly, mate, you could crack on a lot faster than that, it's itching like mad.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
  note: 'voice: terry'
- id: vel-scr-pct-02
  trajectory: scratching
  utterance: Increase scratch rate twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
  note: 'voice: dev'
- id: vel-scr-slower-03
  trajectory: scratching
  utterance: She'd like it slower, please, it's making her jumpy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: 'voice: rosa'
- id: vel-scr-tad-04
  trajectory: scratching
  utterance: Nobbut a tad quicker, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id002
      - 1.05
      - 1.6
  note: 'voice: peggy'
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Dig in harder, I can't feel a blooming thing.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: up
  note: 'voice: terry'
- id: frc-scr-ease-02
  trajectory: scratching
  utterance: Ooh, sorry, could you maybe ease off the pressure a little? It's a bit scratchy. Well, I suppose it would be.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: &id001
      - 0.6
      - 0.95
  note: 'voice: helen'
- id: frc-scr-pct-03
  trajectory: scratching
  utterance: Ten percent less force.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor:
      - 0.85
      - 0.95
  note: 'voice: dev'
- id: pos-scr-up-01
  trajectory: scratching
  utterance: It's higher up, love, where t'itch is. Go on up me arm a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: 'voice: peggy'
- id: pos-scr-away-02
  trajectory: scratching
  utterance: You're right on her wrist bone and she doesn't like it, keep off it a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
  note: 'voice: rosa'
- id: pos-scr-toward-03
  trajectory: scratching
  utterance: Come in a bit tighter to the wrist, that's where it's really itching.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
  note: 'voice: terry'
- id: stage-scr-in-01
  trajectory: scratching
  utterance: Could you perhaps take it a bit slower on the way in? Before you start, I mean. I get a bit nervous.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: *id001
      unchanged:
        near: left wrist
  note: 'voice: helen'
- id: stage-scr-retract-02
  trajectory: scratching
  utterance: Retract faster after the scratch cycle.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
        near: left wrist
  note: 'voice: dev'
- id: multi-scr-harderfaster-01
  trajectory: scratching
  utterance: Harder and quicker, mate, it's driving me up the wall.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: up
    velocity:
      at: all
      factor: up
  note: 'voice: terry'
- id: multi-scr-gentleup-02
  trajectory: scratching
  utterance: Gentler, love, and a bit further up toward me elbow.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
    position:
      at:
        near: left wrist
      toward: left elbow
  note: 'voice: peggy'
- id: multi-scr-slowsoft-03
  trajectory: scratching
  utterance: He says slow down, and not so hard on his wrist.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: left wrist
      factor: down
  note: 'voice: rosa'
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Force up fifty percent.
    reply: "global:\n    force: 1.5\nI'm pressing fifty percent harder."
  utterance: Another fifty percent.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor:
      - 1.4
      - 1.6
  note: 'voice: dev'
- id: hist-scr-halfway-02
  trajectory: scratching
  history:
  - utterance: Speed it up a bit, would you?
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Whoa, whoa, that's a bit much, knock it back halfway, yeah?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.85
  note: 'voice: terry'
- id: hist-scr-answer-03
  trajectory: scratching
  history:
  - utterance: Hmm, it's not quite, I don't know.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: I suppose, maybe a little further up? Towards the elbow?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: 'voice: helen'
- id: asr-scr-faster-01
  trajectory: scratching
  utterance: scratch a tad quick or would you
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id002
  note: 'voice: ken'
- id: asr-scr-higher-02
  trajectory: scratching
  utterance: its itching hire up my arm
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
  note: 'voice: ken'
- id: asr-scr-pressure-03
  trajectory: scratching
  utterance: less pleasure on the risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
  note: 'voice: ken'
- id: stop-scr-01
  trajectory: scratching
  utterance: Right, you can stop now, mate, that's sorted the itch.
  expect:
    outcome: stop
  note: 'voice: terry'
- id: stop-scr-02
  trajectory: scratching
  utterance: Oh, could you stop, please? Sorry. Just stop for a moment.
  expect:
    outcome: stop
  note: 'voice: helen'
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: Don't stop, love, that's champion, keep going just like that.
  expect:
    outcome: ignore
  note: 'voice: peggy'
- id: clar-scr-01
  trajectory: scratching
  utterance: That's not effective.
  expect:
    outcome: clarify
  note: 'voice: dev'
- id: clar-scr-02
  trajectory: scratching
  utterance: Oh, she's screwing her face up at that, she's not keen.
  expect:
    outcome: clarify
  note: 'voice: rosa'
- id: ign-scr-01
  trajectory: scratching
  utterance: Did you catch the snooker last night? Cracking final.
  expect:
    outcome: ignore
  note: 'voice: terry'
- id: ign-scr-02
  trajectory: scratching
  utterance: Ee, it's right parky in here today.
  expect:
    outcome: ignore
  note: 'voice: peggy'
- id: imp-scr-01
  trajectory: scratching
  utterance: When you're done there could you do the back of his right knee? It's been itching all week.
  expect:
    outcome: no_change
  note: 'voice: rosa'
