# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: Aw, come on, you can go quicker than that.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'voice: Walt, chatty American retiree'
- id: vel-scr-slightly-slower-02
  trajectory: scratching
  utterance: Could you, maybe, go just slightly slower? Only if that's alright.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Priya, hedges a lot'
- id: vel-scr-quarter-faster-03
  trajectory: scratching
  utterance: Bump the stroke speed up twenty-five percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.2, 1.3]
  note: 'voice: Dev, terse lab engineer'
- id: vel-scr-much-slower-04
  trajectory: scratching
  utterance: Eh, slow right down, love, you're going like the clappers.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: He says he can barely feel it, can you press harder?
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Ana, carer speaking for her father'
- id: frc-scr-lot-harder-02
  trajectory: scratching
  utterance: Gosh, that's like being tickled with a feather. Dig in a lot harder, will ya?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
  note: 'voice: Walt, chatty American retiree'
- id: frc-scr-lighter-03
  trajectory: scratching
  utterance: Force down twenty percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.77, 0.83]
  note: 'voice: Dev, terse lab engineer'
- id: pos-scr-up-arm-01
  trajectory: scratching
  utterance: A bit further up me arm, love, that's where the itch is.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: pos-scr-away-wrist-02
  trajectory: scratching
  utterance: Um, sorry, I think it's a little too close to the wrist bone, maybe move away from it a bit?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Priya, hedges a lot'
- id: pos-scr-toward-elbow-03
  trajectory: scratching
  utterance: Could you scoot on over toward my elbow some? The itch is more up that way.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Walt, chatty American retiree'
- id: stage-scr-approach-slower-01
  trajectory: scratching
  utterance: Take it nice and easy on the way in, that thing coming at me makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: 'voice: Walt, chatty American retiree'
- id: stage-scr-exit-faster-02
  trajectory: scratching
  utterance: Exit faster once you're done.
  expect:
    outcome: change
    velocity:
      at: [13]
      factor: up
      unchanged: *id001
  note: 'voice: Dev, terse lab engineer'
- id: multi-scr-slower-harder-01
  trajectory: scratching
  utterance: Slower and a bit harder, love, you're just skimming it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: multi-scr-faster-up-02
  trajectory: scratching
  utterance: He'd like it faster, and further up toward the elbow if you can.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Ana, carer speaking for her father'
- id: hist-scr-less-01
  trajectory: scratching
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Okay, now that's overdoing it a smidge. Back it off just a little.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: 'voice: Walt, chatty American retiree'
- id: hist-scr-other-way-02
  trajectory: scratching
  history:
  - {utterance: 'Could you move up my arm a little?', reply: "left elbow:\n    attract: 1.5\nI'm moving\
      \ a little further up your arm."}
  utterance: Oh, sorry, no, I think I meant the other way, actually.
  expect:
    outcome: change
    position:
      at: [4, 6, 8, 10, 12]
      away_from: left elbow
  note: 'voice: Priya, hedges a lot'
- id: hist-scr-clar-answer-03
  trajectory: scratching
  history:
  - {utterance: 'Eh, that''s not right, that.', reply: "global:\n    clarification: true\nWhat would you\
      \ like me to change?"}
  utterance: It wants to be lighter, love, it's scratching me raw.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: hist-scr-again-04
  trajectory: scratching
  history:
  - {utterance: Speed down fifty percent., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Once more, same amount.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Dev, terse lab engineer'
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: scratch a little hard or
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: 'voice: Gerald, speech badly recognised'
- id: asr-scr-not-so-fast-02
  trajectory: scratching
  utterance: knots so fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Gerald, speech badly recognised'
- id: asr-scr-elbow-03
  trajectory: scratching
  utterance: further up towards my elba
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: 'voice: Gerald, speech badly recognised'
- id: stop-scr-01
  trajectory: scratching
  utterance: Oh, um, sorry, could you please stop now?
  expect: {outcome: stop}
  note: 'voice: Priya, hedges a lot'
- id: stop-scr-02
  trajectory: scratching
  utterance: Okay buddy, that's plenty, you can stop now, thanks.
  expect: {outcome: stop}
  note: 'voice: Walt, chatty American retiree'
- id: stop-scr-not-a-stop-03
  trajectory: scratching
  utterance: Stop scratching so hard, love, you'll have the skin off me!
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: clar-scr-01
  trajectory: scratching
  utterance: Hmm, he's pulling a face, I don't think he likes that.
  expect: {outcome: clarify}
  note: 'voice: Ana, carer speaking for her father'
- id: clar-scr-02
  trajectory: scratching
  utterance: Um, I'm not sure that's quite, um... hmm.
  expect: {outcome: clarify}
  note: 'voice: Priya, hedges a lot'
- id: ign-scr-01
  trajectory: scratching
  utterance: Boy, the Cubs really blew it last night, didn't they.
  expect: {outcome: ignore}
  note: 'voice: Walt, chatty American retiree'
- id: ign-scr-02
  trajectory: scratching
  utterance: Ooh, that's grand, that. That's the spot.
  expect: {outcome: ignore}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: imp-scr-01
  trajectory: scratching
  utterance: Hey, when you're done there, could you do my back, right in the middle?
  expect: {outcome: no_change}
  note: 'voice: Walt, chatty American retiree'
