# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Eeh, steady on, love, there's no fire, you're going at it like a bull at a gate wi' that cloth.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: 'Wipe speed: plus fifty percent.'
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
  note: 'voice: Raj (terse lab engineer)'
- id: vel-bath-faster-03
  trajectory: bathing
  utterance: Oh honey, at this rate we'll be here till Christmas, you can pick up the pace a little, I promise I won't fall apart.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Brenda (chatty, American)'
- id: vel-bath-slower-04
  trajectory: bathing
  utterance: Um, sorry, would it be possible to go maybe just a tiny bit slower? If that's okay.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Theo (hedges a lot)'
- id: frc-bath-lighter-01
  trajectory: bathing
  utterance: She's got really thin skin these days, could you go a lot lighter with the cloth?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: Marisol (carer speaking for a parent)'
- id: frc-bath-firmer-02
  trajectory: bathing
  utterance: You know, I can hardly feel that washcloth at all, you can really get in there and scrub, I won't break.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Brenda (chatty, American)'
- id: frc-bath-elbow-03
  trajectory: bathing
  utterance: Go easy round me elbow, it's been giving me gyp all week.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: pos-bath-away-wrist-01
  trajectory: bathing
  utterance: Sorry, um, could you sort of keep a bit more distance from my wrist?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Theo (hedges a lot)'
- id: pos-bath-up-chain-02
  trajectory: bathing
  utterance: Extend the stroke further up the arm, past the elbow.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: 'voice: Raj (terse lab engineer)'
- id: pos-bath-toward-elbow-03
  trajectory: bathing
  utterance: Mum likes it right into the crook of her elbow, can you get in closer there?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
  note: 'voice: Marisol (carer speaking for a parent)'
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: When you're coming in at the start, slow yourself down a bit, you give me a fright swinging in like that.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: stage-bath-retreat-02
  trajectory: bathing
  utterance: And once you've finished and you're heading off at the end, no need to dawdle, you can zip away quicker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
  note: 'voice: Brenda (chatty, American)'
- id: multi-bath-slow-soft-01
  trajectory: bathing
  utterance: I think, um, slower, and maybe a little softer too? Sorry.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Theo (hedges a lot)'
- id: multi-bath-fast-elbow-02
  trajectory: bathing
  utterance: Speed up overall. More force at the elbow only.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: 'voice: Raj (terse lab engineer)'
- id: hist-bath-more-slower-01
  trajectory: bathing
  history:
  - {utterance: 'Slow down a touch, love.', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: A bit more yet, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: hist-bath-undo-force-02
  trajectory: bathing
  history:
  - {utterance: 'Could you scrub harder?', reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Ooh no, no, that's way too much now, put it back how it was before, please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.6]
  note: 'voice: Brenda (chatty, American)'
- id: hist-bath-meant-elbow-03
  trajectory: bathing
  history:
  - {utterance: Be gentler on her wrist., reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."}
  utterance: No, sorry, I meant her elbow, the wrist was fine.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: 'voice: Marisol (carer speaking for a parent)'
- id: hist-bath-clar-answer-04
  trajectory: bathing
  history:
  - {utterance: 'Hmm, I''m not sure about that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's, um, kind of scrubbing too hard, I think.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Theo (hedges a lot)'
- id: asr-bath-faster-01
  trajectory: bathing
  utterance: could you wipe a bit fast or my arms getting cold
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-bath-wrist-02
  trajectory: bathing
  utterance: go more jen tell round my risk its a bit sore
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: Walt (badly recognised speech, ASR output)'
- id: asr-bath-slower-03
  trajectory: bathing
  utterance: slow were love your rushing me
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: stop-bath-explicit-01
  trajectory: bathing
  utterance: Ey, stop, stop! You've caught me watch strap.
  expect: {outcome: stop}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: stop-bath-explicit-02
  trajectory: bathing
  utterance: Stop the motion, please.
  expect: {outcome: stop}
  note: 'voice: Raj (terse lab engineer)'
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: Could you, um, stop scrubbing quite so hard?
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Theo (hedges a lot)'
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I don't know, something about that just feels kind of off to me.
  expect: {outcome: clarify}
  note: 'voice: Brenda (chatty, American)'
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: That doesn't feel right on me elbow, that.
  expect: {outcome: clarify}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming over Sunday with the grandkids, and she's bringing that lemon cake I like.
  expect: {outcome: ignore}
  note: 'voice: Brenda (chatty, American)'
- id: ign-bath-02
  trajectory: bathing
  utterance: Mum, Jean from next door says she'll pop round about four.
  expect: {outcome: ignore}
  note: 'voice: Marisol (carer speaking for a parent)'
- id: imp-bath-01
  trajectory: bathing
  utterance: Can you warm that water up a bit, love? It's nithering.
  expect: {outcome: no_change}
  note: 'voice: Agnes (80s, Yorkshire dialect)'
