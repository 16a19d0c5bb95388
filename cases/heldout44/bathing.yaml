# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: "Ooh, steady on, love, there's no rush, we've got all afternoon."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: "Twenty percent more speed across the whole run."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: vel-bath-faster-03
  trajectory: bathing
  utterance: "Honestly buddy, you can pick up the pace quite a bit, I've got the game on at four."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 3.0]
- id: vel-bath-wrist-04
  trajectory: bathing
  utterance: "Um, I'm sorry, would it be alright to go maybe just a tiny bit slower over my wrist? Only if it's no bother."
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [0.55, 0.97]
      unchanged: {near: left elbow}
- id: frc-bath-softer-01
  trajectory: bathing
  utterance: "Mum's skin is ever so thin these days, could you ease off the pressure a lot for her?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.3, 0.6]
- id: frc-bath-elbow-02
  trajectory: bathing
  utterance: "Contact force at the elbow is too low. Double it there."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [1.6, 2.2]
      unchanged: {near: left wrist}
- id: frc-bath-firmer-03
  trajectory: bathing
  utterance: "Don't be shy with that cloth, love, press a bit firmer, I'll not break."
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: pos-bath-away-01
  trajectory: bathing
  utterance: "Could you stay clear of my wrist, buddy? That's where they had the IV in."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-elbow-02
  trajectory: bathing
  utterance: "Get right into the crook of me elbow, love, it never gets done properly."
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-down-03
  trajectory: bathing
  utterance: "Sorry, um, could you perhaps work a bit further down my arm? Like, more towards the hand end?"
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left wrist
- id: pos-bath-up-04
  trajectory: bathing
  utterance: "Stroke should continue further up the arm, past the elbow."
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: "When you first come in towards him, could you come in more slowly? It makes him jump."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-retreat-02
  trajectory: bathing
  utterance: "When you're all done and pulling away at the end, you can just zip on out of there, no need to dawdle."
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
- id: multi-bath-01
  trajectory: bathing
  utterance: "Slow down a touch and don't scrub so hard, love."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.97]
    force: {at: all, factor: down}
- id: multi-bath-02
  trajectory: bathing
  utterance: "Speed up overall, but reduce force at the wrist."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: "Could you go a little gentler, please?"
    reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
  utterance: "Um, sorry, maybe just a smidge more than that?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.97]
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: "Can you hurry it up?"
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: "Whoa, nope, scratch that, put it back how it was."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.7]
- id: hist-bath-meant-03
  trajectory: bathing
  history:
  - utterance: "She'd like it gentler on her wrist."
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
  utterance: "Sorry, no, she meant her elbow, not her wrist."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: asr-bath-01
  trajectory: bathing
  utterance: "can we go a little slow or please"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.97]
  note: 'ASR of: a little slower'
- id: asr-bath-02
  trajectory: bathing
  utterance: "your pressing to hard on my rest"
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'ASR of: wrist'
- id: asr-bath-03
  trajectory: bathing
  utterance: "you can press a bit hard or if you like"
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
  note: 'ASR of: harder'
- id: stop-bath-01
  trajectory: bathing
  utterance: "Ey, stop, stop, that's enough now!"
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: "Stop the motion, I need to recheck the sensor."
  expect: {outcome: stop}
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: "Sorry, could you stop rubbing so hard on my elbow? It's a bit tender."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: clar-bath-01
  trajectory: bathing
  utterance: "Hmm, nah, that's kinda weird, I dunno."
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: "Something's not right at me elbow."
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: "Mum, did you want the telly on after this?"
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: "Man, the bullpen was a total disaster last night."
  expect: {outcome: ignore}
- id: imp-bath-01
  trajectory: bathing
  utterance: "That water's gone stone cold, can you warm it up a bit?"
  expect: {outcome: no_change}
