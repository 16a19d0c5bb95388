# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-thanksgiving-01
  trajectory: feeding
  utterance: Oh my gosh, I could've eaten a whole Thanksgiving dinner by now, can we speed this up a lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
  note: 'voice: DON'
- id: vel-feed-sharpish-02
  trajectory: feeding
  utterance: Look sharpish, love, me soup's going cold.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: PEG'
- id: vel-feed-fifty-03
  trajectory: feeding
  utterance: Speed plus fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
  note: 'voice: TOM'
- id: vel-feed-keep-up-04
  trajectory: feeding
  utterance: He's struggling to keep up, could you slow it down just slightly for him?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: AIS'
- id: frc-feed-lip-01
  trajectory: feeding
  utterance: I think, um, the spoon's pressing a little hard on my lip? Maybe softer?
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: GER'
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: Scoop with more force. It's coming up empty.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: 'voice: TOM'
- id: frc-feed-teeth-03
  trajectory: feeding
  utterance: She'd like it gentler all round, she's got sensitive teeth.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: AIS'
- id: pos-feed-nearer-01
  trajectory: feeding
  utterance: Fetch it a touch closer to me mouth, love, I'm having to stretch for it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: PEG'
- id: pos-feed-in-my-face-02
  trajectory: feeding
  utterance: Whoa, you're getting right up in my face there, back up a little?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: DON'
- id: pos-feed-lower-nose-03
  trajectory: feeding
  utterance: Could the spoon maybe be a tiny bit lower? It's sort of up by my nose.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: down
  note: 'voice: GER'
- id: stage-feed-transit-01
  trajectory: feeding
  utterance: Faster on the transit to the mouth.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: {near: bowl}
  note: 'voice: TOM'
- id: stage-feed-back-to-bowl-02
  trajectory: feeding
  utterance: On the way back down to the bowl you can take it slower, there's no hurry for that bit.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: down
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
  note: 'voice: DON'
- id: stage-feed-wobbles-03
  trajectory: feeding
  utterance: When you're bringing it up to me, could you, um, go just a little slower? It wobbles.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: {near: bowl}
  note: 'voice: GER'
- id: multi-feed-quick-lips-01
  trajectory: feeding
  utterance: She wants it quicker overall but gentler when the spoon touches her lips.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: AIS'
- id: multi-feed-double-closer-02
  trajectory: feeding
  utterance: Double speed. Bit closer to mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: TOM'
- id: hist-feed-even-faster-01
  trajectory: feeding
  history:
  - {utterance: 'Go a little faster, please.', reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: Mmm, even faster than that, honestly.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: DON'
- id: hist-feed-other-way-02
  trajectory: feeding
  history:
  - {utterance: Come closer to me mouth., reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
  utterance: Ooh no, that's too close now, go back t'other way a bit.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: 'voice: PEG'
- id: hist-feed-gentle-still-03
  trajectory: feeding
  history:
  - {utterance: 'Could you be gentler with the spoon at my mouth?', reply: "mouth:\n    force: 1/2.0\nI'll be gentler at your mouth."}
  utterance: Hmm, sorry, a bit more gentle still, if possible?
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: GER'
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: can you come closer to my mouse
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'voice: ASR'
- id: asr-feed-fast-or-02
  trajectory: feeding
  utterance: go fast or the foods getting cold
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: ASR'
- id: asr-feed-soft-her-03
  trajectory: feeding
  utterance: bit soft her on my lips please
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'voice: ASR'
- id: stop-feed-full-01
  trajectory: feeding
  utterance: Right, stop now, love, I'm stuffed.
  expect: {outcome: stop}
  note: 'voice: PEG'
- id: stop-feed-cough-02
  trajectory: feeding
  utterance: Wait wait wait, stop please, I need to cough.
  expect: {outcome: stop}
  note: 'voice: DON'
- id: stop-feed-dont-stop-03
  trajectory: feeding
  utterance: Don't stop, he's fine, he was just clearing his throat.
  expect: {outcome: no_change}
  note: 'voice: AIS'
- id: clar-feed-not-right-01
  trajectory: feeding
  utterance: Eee, I don't like that, that's not right.
  expect: {outcome: clarify}
  note: 'voice: PEG'
- id: clar-feed-mouth-unhappy-02
  trajectory: feeding
  utterance: Hmm, she's not happy with something at her mouth.
  expect: {outcome: clarify}
  note: 'voice: AIS'
- id: ign-feed-leek-01
  trajectory: feeding
  utterance: Is this the, um, the leek and potato? I think it might be.
  expect: {outcome: no_change}
  note: 'voice: GER'
- id: ign-feed-compliments-02
  trajectory: feeding
  utterance: Mm, that's real good soup, my compliments to whoever made it.
  expect: {outcome: ignore}
  note: 'voice: DON'
- id: imp-feed-fork-01
  trajectory: feeding
  utterance: Switch to the fork.
  expect: {outcome: no_change}
  note: 'voice: TOM'
