# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Ooh, slow down a bit, pet, you're rushing me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: Speed up fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
  note: 'voice: Dev, terse lab engineer'
- id: vel-bath-elbow-slower-03
  trajectory: bathing
  utterance: Um, I think maybe you could go a little slower when you get to my elbow? If that's okay.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Priya, hedges a lot'
- id: vel-bath-much-slower-04
  trajectory: bathing
  utterance: Whoa there, partner, that's way too quick for an old fella like me. Take it a whole lot slower,
    would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: 'voice: Walt, chatty American retiree'
- id: frc-bath-gentler-01
  trajectory: bathing
  utterance: My dad says you're scrubbing him a bit hard, could you ease off?
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Ana, carer speaking for her father'
- id: frc-bath-elbow-firmer-02
  trajectory: bathing
  utterance: You can give it a bit more welly round me elbow, love, it's barely touching.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: frc-bath-double-03
  trajectory: bathing
  utterance: Contact force, double it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
  note: 'voice: Dev, terse lab engineer'
- id: pos-bath-away-wrist-01
  trajectory: bathing
  utterance: Sorry, would it be possible to, um, keep a bit further away from my wrist?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Priya, hedges a lot'
- id: pos-bath-up-arm-02
  trajectory: bathing
  utterance: You're only doing the bottom half of my arm there. Can you work on up a ways, past the elbow?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: 'voice: Walt, chatty American retiree'
- id: pos-bath-toward-wrist-03
  trajectory: bathing
  utterance: Come down nearer me wrist, love, you're leaving a dry bit at the bottom.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: stage-bath-return-faster-01
  trajectory: bathing
  utterance: Return leg can be faster.
  expect:
    outcome: change
    velocity:
      at: [18]
      factor: up
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: 'voice: Dev, terse lab engineer'
- id: stage-bath-approach-slower-02
  trajectory: bathing
  utterance: Could you come in a bit slower at the start? Dad gets startled when the arm comes at him.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
  note: 'voice: Ana, carer speaking for her father'
- id: multi-bath-quicker-wrist-gentler-01
  trajectory: bathing
  utterance: Well now, I'd like it a touch quicker overall, but go easier on the wrist, it's got a bit
    of arthritis in it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: Walt, chatty American retiree'
- id: multi-bath-slower-firmer-02
  trajectory: bathing
  utterance: If you don't mind, maybe slow down a little and, um, press a bit more firmly?
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
  note: 'voice: Priya, hedges a lot'
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - {utterance: 'Gentler, love.', reply: "global:\n    force: 1/2.0\nI'm being gentler."}
  utterance: Bit more, pet, it's still a tad rough.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - {utterance: Speed times two., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Negative, roll that back.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.75]
  note: 'voice: Dev, terse lab engineer'
- id: hist-bath-meant-elbow-03
  trajectory: bathing
  history:
  - {utterance: He'd like it softer on his wrist., reply: "left wrist:\n    force: 1/2.0\nI'll be gentler\
      \ at his wrist."}
  utterance: No, sorry, it's his elbow that's bothering him, not the wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: 'voice: Ana, carer speaking for her father'
- id: hist-bath-clar-answer-04
  trajectory: bathing
  history:
  - {utterance: 'Hmm, I''m not sure about that.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change?"}
  utterance: Oh, um, I suppose it just feels a little too quick, maybe?
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Priya, hedges a lot'
- id: asr-bath-slower-01
  trajectory: bathing
  utterance: could you go slow or a bit
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Gerald, speech badly recognised'
- id: asr-bath-wrist-gentle-02
  trajectory: bathing
  utterance: can you be jen tell on my rest
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: Gerald, speech badly recognised'
- id: asr-bath-elbow-harder-03
  trajectory: bathing
  utterance: pressed harder at the elbows
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: 'voice: Gerald, speech badly recognised'
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop! That's enough now, love.
  expect: {outcome: stop}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: stop-bath-02
  trajectory: bathing
  utterance: Hey, hold on, stop a second, I've got an itch on my nose.
  expect: {outcome: stop}
  note: 'voice: Walt, chatty American retiree'
- id: stop-bath-not-a-stop-03
  trajectory: bathing
  utterance: Could you stop rubbing so hard on his elbow? It's going red.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Ana, carer speaking for her father'
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I dunno, something about that just doesn't sit right with me.
  expect: {outcome: clarify}
  note: 'voice: Walt, chatty American retiree'
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: Eee, that's a funny feeling round me elbow.
  expect: {outcome: clarify}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming round later with the grandkids, you know.
  expect: {outcome: ignore}
  note: 'voice: Walt, chatty American retiree'
- id: ign-bath-02
  trajectory: bathing
  utterance: Dad, do you want your cardigan on after this?
  expect: {outcome: ignore}
  note: 'voice: Ana, carer speaking for her father'
- id: imp-bath-01
  trajectory: bathing
  utterance: Can you make the water a bit warmer? It's nithering.
  expect: {outcome: no_change}
  note: 'voice: Maureen, older woman, Yorkshire dialect'
