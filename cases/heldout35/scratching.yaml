# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-quicker-01
  trajectory: scratching
  utterance: Could you scratch a bit quicker? It's itching like crazy and that slow back-and-forth is driving me nuts.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-tad-slower-02
  trajectory: scratching
  utterance: Nay, that's too quick for me, slow down a tad.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-scr-double-03
  trajectory: scratching
  utterance: Scratch at double the rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: frc-scr-welly-01
  trajectory: scratching
  utterance: Put some welly into it, love, I can barely feel that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-red-marks-02
  trajectory: scratching
  utterance: That's leaving red marks on her, can you go a good bit lighter?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-slightly-03
  trajectory: scratching
  utterance: Maybe... just slightly harder? Sorry, I mean, only a little.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: pos-scr-up-arm-01
  trajectory: scratching
  utterance: The itch is more up my arm, a ways above where you are now.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-forearm-02
  trajectory: scratching
  utterance: Move up the forearm a few centimetres.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-bruise-03
  trajectory: scratching
  utterance: Not right on the wrist bone, she's got a bruise there. Keep off it a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-nearer-elbow-04
  trajectory: scratching
  utterance: Um, it's sort of... nearer my elbow, I think? Maybe move over that way a little?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: When you're first coming at me arm, go slower, you make me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: stage-scr-retract-02
  trajectory: scratching
  utterance: Retract faster after scratching.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      factor: up
      unchanged: *id001
- id: multi-scr-harder-faster-01
  trajectory: scratching
  utterance: Okay, so, a little harder and a little faster would be just perfect, I think.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-scr-gentler-up-02
  trajectory: scratching
  utterance: Gentler, please, but further up her arm, toward the elbow.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-bit-more-01
  trajectory: scratching
  history:
  - utterance: Harder, love.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Bit more yet.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-scr-overshot-02
  trajectory: scratching
  history:
  - utterance: Speed up.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Overshot. Bring it down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-scr-clar-answer-03
  trajectory: scratching
  history:
  - utterance: I don't know, it's just... weird?
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: I guess it's... it kind of scrapes? Like, too rough maybe?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-scr-other-way-04
  trajectory: scratching
  history:
  - utterance: Go a bit further up my arm.
    reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
  utterance: Shoot, no, the other way, back down toward my wrist.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
- id: asr-scr-fast-or-01
  trajectory: scratching
  utterance: scratch a little fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-scr-for-the-up-02
  trajectory: scratching
  utterance: could you go for the up my arm
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-risk-03
  trajectory: scratching
  utterance: not so hard on the risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
- id: stop-scr-halt-01
  trajectory: scratching
  utterance: Halt. Stop now.
  expect:
    outcome: stop
- id: stop-scr-had-enough-02
  trajectory: scratching
  utterance: Please stop, she's had enough.
  expect:
    outcome: stop
- id: stop-scr-skin-off-03
  trajectory: scratching
  utterance: Stop pressing that hard, love, you'll have me skin off.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: clar-scr-not-doing-it-01
  trajectory: scratching
  utterance: Hmm. Nope, that's not really doing it for me.
  expect:
    outcome: clarify
- id: clar-scr-spot-02
  trajectory: scratching
  utterance: She says it's not quite the right spot.
  expect:
    outcome: clarify
- id: ign-scr-phone-01
  trajectory: scratching
  utterance: Oh, sorry, I was talking to my sister on the phone.
  expect:
    outcome: ignore
- id: ign-scr-trial-note-02
  trajectory: scratching
  utterance: Note for the log, trial four starting now.
  expect:
    outcome: no_change
- id: imp-scr-ankle-01
  trajectory: scratching
  utterance: Could you get my ankle next? It's been itching all morning.
  expect:
    outcome: no_change
