# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-half-01
  trajectory: scratching
  utterance: Slower. Half speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
  note: 'voice: TOM'
- id: vel-scr-dizzy-02
  trajectory: scratching
  utterance: Oh gosh, that's so fast it's making me dizzy just watching it, slow way down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: DON'
- id: vel-scr-quicker-03
  trajectory: scratching
  utterance: Go on, a bit quicker, it's only an itch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: PEG'
- id: frc-scr-barely-01
  trajectory: scratching
  utterance: He can barely feel it, could you scratch a bit harder?
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: AIS'
- id: frc-scr-tiny-lighter-02
  trajectory: scratching
  utterance: Um, it's maybe a tiny bit too firm? Could you lighten up just slightly?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: GER'
- id: frc-scr-triple-03
  trajectory: scratching
  utterance: Force times three.
  expect:
    outcome: change
    force:
      at: all
      factor: [2.8, 3.05]
  note: 'voice: TOM'
- id: pos-scr-higher-arm-01
  trajectory: scratching
  utterance: Nay, it's higher up me arm where it's itching, love.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: PEG'
- id: pos-scr-halfway-02
  trajectory: scratching
  utterance: It's not really on my wrist, it's more like halfway to my elbow, can you move toward the elbow?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: DON'
- id: pos-scr-keep-off-03
  trajectory: scratching
  utterance: Could you perhaps keep off the wrist bone itself? It's a bit sore there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: GER'
- id: pos-scr-up-her-arm-04
  trajectory: scratching
  utterance: Mum says could you go up her arm a bit, it's not right on the wrist.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: AIS'
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Could you, um, maybe come in a little slower before you start? It makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: 'voice: GER'
- id: stage-scr-zip-back-02
  trajectory: scratching
  utterance: And when you're done you can zip on outta there, no need to dawdle on the way back.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
  note: 'voice: DON'
- id: multi-scr-faster-less-01
  trajectory: scratching
  utterance: Faster, and less force.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
  note: 'voice: TOM'
- id: multi-scr-touch-ticket-02
  trajectory: scratching
  utterance: Slow down a touch and scratch a bit harder, love, that's the ticket.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: PEG'
- id: hist-scr-smidge-01
  trajectory: scratching
  history:
  - {utterance: 'Can you go a little further up my arm?', reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."}
  utterance: Perfect, just a smidge more that way.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: DON'
- id: hist-scr-revert-02
  trajectory: scratching
  history:
  - {utterance: Force down., reply: "global:\n    force: 1/2.0\nI'm halving the force."}
  utterance: Nope, revert that. Previous setting was better.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.7, 2.3]
  note: 'voice: TOM'
- id: hist-scr-answer-slow-03
  trajectory: scratching
  history:
  - {utterance: It feels a bit strange., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Oh, um, I suppose it's a bit too slow, maybe?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: GER'
- id: asr-scr-hard-her-01
  trajectory: scratching
  utterance: scratch hard her please i cant feel it
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: ASR'
- id: asr-scr-fast-or-02
  trajectory: scratching
  utterance: a little bit fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: ASR'
- id: asr-scr-to-words-03
  trajectory: scratching
  utterance: scratch further up to words the elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: ASR'
- id: asr-scr-risk-04
  trajectory: scratching
  utterance: your to hard on the risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: 'voice: ASR'
- id: stop-scr-plenty-01
  trajectory: scratching
  utterance: Okay okay, stop, that's plenty, thank you!
  expect: {outcome: stop}
  note: 'voice: DON'
- id: stop-scr-arm-02
  trajectory: scratching
  utterance: Stop. Stop the arm.
  expect: {outcome: stop}
  note: 'voice: TOM'
- id: stop-scr-not-soft-03
  trajectory: scratching
  utterance: Tha can stop being so soft with it, I can hardly feel owt.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: PEG'
- id: clar-scr-face-01
  trajectory: scratching
  utterance: Ooh, he's grimacing, I'm not sure he's happy with that.
  expect: {outcome: clarify}
  note: 'voice: AIS'
- id: clar-scr-wrong-02
  trajectory: scratching
  utterance: No. That's wrong.
  expect: {outcome: clarify}
  note: 'voice: TOM'
- id: ign-scr-tired-01
  trajectory: scratching
  utterance: Sorry, I'm just a bit tired today, I didn't sleep very well.
  expect: {outcome: ignore}
  note: 'voice: GER'
- id: ign-scr-game-02
  trajectory: scratching
  utterance: Did you see the game last night? Unbelievable, honestly.
  expect: {outcome: ignore}
  note: 'voice: DON'
- id: imp-scr-back-01
  trajectory: scratching
  utterance: Can tha do me back an' all? It's itching summat rotten.
  expect: {outcome: no_change}
  note: 'voice: PEG'
