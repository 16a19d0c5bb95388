# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: Man, that's the slowest scratch in history, can you pick up the pace?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Hank (chatty American)'
- id: vel-scr-much-02
  trajectory: scratching
  utterance: He's saying it's way too quick, it's making him jumpy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: vel-scr-half-03
  trajectory: scratching
  utterance: Halve the oscillation speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
  note: 'voice: Raj (terse lab engineer)'
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Oh, you can give it a proper good scratch, love, I can hardly feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Edna (older Yorkshire woman)'
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: Sorry, could it be, um, maybe slightly lighter? Just slightly.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Fiona (hedges a lot)'
- id: frc-scr-dig-03
  trajectory: scratching
  utterance: Dig in a wee bit harder, it's still itchy.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: pos-scr-uparm-01
  trajectory: scratching
  utterance: It's further up where it itches, love, up me arm a bit.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Edna (older Yorkshire woman)'
- id: pos-scr-offbone-02
  trajectory: scratching
  utterance: You're right on her wrist bone, she says move off it a little.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: pos-scr-elbow-03
  trajectory: scratching
  utterance: Honestly the itch is more over toward my elbow, like halfway up.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Hank (chatty American)'
- id: pos-scr-wrist-04
  trajectory: scratching
  utterance: Um, it's maybe a little lower than that? Sort of right by the wrist joint?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: 'voice: Fiona (hedges a lot)'
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: When you're reaching over to my arm at the beginning, could you maybe come a little slower?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: 'voice: Fiona (hedges a lot)'
- id: stage-scr-leave-02
  trajectory: scratching
  utterance: Once you've done scratching, you can whizz off back a bit quicker, love.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
  note: 'voice: Edna (older Yorkshire woman)'
- id: multi-scr-freq-01
  trajectory: scratching
  utterance: Frequency up, pressure down.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
  note: 'voice: Raj (terse lab engineer)'
- id: multi-scr-hardhigh-02
  trajectory: scratching
  utterance: Can you do it a little harder and a bit higher up, like toward the elbow? That's where the real itch is.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Hank (chatty American)'
- id: hist-scr-harder-01
  trajectory: scratching
  history:
  - {utterance: 'Scratch a bit harder, love.', reply: "global:\n    force: 1.5\nI'm scratching a bit harder."}
  utterance: Ooh, harder still, that's the spot.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Edna (older Yorkshire woman)'
- id: hist-scr-further-02
  trajectory: scratching
  history:
  - {utterance: Further up my arm., reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."}
  utterance: Aye, a wee bit further yet.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: hist-scr-clar-03
  trajectory: scratching
  history:
  - {utterance: 'Hmm, that''s... I don''t know.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: I think maybe it's just a tiny bit too quick?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Fiona (hedges a lot)'
- id: asr-scr-higher-01
  trajectory: scratching
  utterance: scratch further up my alarm
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: arm'
- id: asr-scr-harder-02
  trajectory: scratching
  utterance: a little hard or please
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: harder'
- id: asr-scr-bone-03
  trajectory: scratching
  utterance: not right on the rest bone
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: wrist'
- id: asr-scr-slower-04
  trajectory: scratching
  utterance: can you go slow her a bit
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: slower'
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop the motion.
  expect: {outcome: stop}
  note: 'voice: Raj (terse lab engineer)'
- id: stop-scr-02
  trajectory: scratching
  utterance: Stop, please, she's had enough for today.
  expect: {outcome: stop}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: Ooh, don't stop, that's bang on the spot, that is.
  expect: {outcome: no_change}
  note: 'voice: Edna (older Yorkshire woman)'
- id: clar-scr-01
  trajectory: scratching
  utterance: Hmm, nah, that's not really doing it for me.
  expect: {outcome: clarify}
  note: 'voice: Hank (chatty American)'
- id: clar-scr-02
  trajectory: scratching
  utterance: She's pulling a face at the wrist, I'm not sure what's wrong.
  expect: {outcome: clarify}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: ign-scr-01
  trajectory: scratching
  utterance: Oh hey, is it supposed to rain this weekend? My tomatoes could use it.
  expect: {outcome: ignore}
  note: 'voice: Hank (chatty American)'
- id: ign-scr-02
  trajectory: scratching
  utterance: Sorry, I'm just a bit nervous, I've never done one of these before.
  expect: {outcome: no_change}
  note: 'voice: Fiona (hedges a lot)'
- id: imp-scr-01
  trajectory: scratching
  utterance: Could ye scratch my back instead? It's murder.
  expect: {outcome: no_change}
  note: 'voice: Dougie (older Scot, often misrecognised)'
