# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Ooh, steady on, love, you're going like the clappers. Slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: vel-bath-02
  trajectory: bathing
  utterance: Speed plus twenty-five percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.2, 1.3]
- id: vel-bath-03
  trajectory: bathing
  utterance: Sorry, would you mind going just a tiny bit slower round my elbow? It's rather bony there.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.6, 0.95]
      unchanged: {near: left wrist}
- id: frc-bath-01
  trajectory: bathing
  utterance: Hey, you can really lean into it, I'm not made of glass, you know? Scrub harder.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-bath-02
  trajectory: bathing
  utterance: She says her wrist has been tender since the fall, can you be gentler there?
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: frc-bath-03
  trajectory: bathing
  utterance: Ee, that's nobbut a tickle. Put a bit more elbow grease into it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.1]
- id: pos-bath-01
  trajectory: bathing
  utterance: Could you go a bit further up my arm? You're kinda missing the middle part.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: I wonder if you could keep a little further away from my wrist? It's a bit sore.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Don't go all the way to the elbow. End the stroke short of it.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: stage-bath-01
  trajectory: bathing
  utterance: When you're done and heading back to where you started, you can totally hustle, no need to crawl.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-02
  trajectory: bathing
  utterance: Come in a bit slower at the start, love, you made me jump coming at me like that.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.6, 0.95]
      unchanged: *id001
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower. And less force.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-bath-02
  trajectory: bathing
  utterance: He'd like it a touch quicker overall, and lighter on his elbow, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: hist-bath-01
  trajectory: bathing
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Ooh, that's too much now, ease it back a little.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.95]
- id: hist-bath-02
  trajectory: bathing
  history:
  - {utterance: Slow down near my wrist., reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down near your wrist."}
  utterance: Oh dear, sorry, I meant my elbow, not my wrist.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
- id: hist-bath-03
  trajectory: bathing
  history:
  - {utterance: This doesn't feel right., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's just kinda rough on the skin, y'know?
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-bath-04
  trajectory: bathing
  history:
  - {utterance: Much faster., reply: "global:\n    velocity: 3.0\nI'm going much faster."}
  utterance: No. Revert the last change, that was excessive.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.42]
- id: asr-bath-01
  trajectory: bathing
  utterance: um could you be more jen tell round my risk its a bit sore
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-02
  trajectory: bathing
  utterance: can you go slow or its making me dizzy
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-bath-03
  trajectory: bathing
  utterance: pressed harder on the elbow bit its not doing anything
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: asr-bath-04
  trajectory: bathing
  utterance: a little bit fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop! Ooh, love, you're nipping me there.
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: I'm so sorry, could you please stop now? I need the loo.
  expect: {outcome: stop}
- id: stop-bath-03
  trajectory: bathing
  utterance: Could you stop scrubbing so hard, man? You'll take my skin off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I'm not sure that's quite how I'd like it...
  expect: {outcome: clarify}
- id: clar-bath-02
  trajectory: bathing
  utterance: She's pulling a face, something about her elbow isn't right.
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: Our Susan's bringing the grandkiddies round on Sunday.
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: Man, this reminds me of the car wash back in Ohio.
  expect: {outcome: ignore}
- id: imp-bath-01
  trajectory: bathing
  utterance: Can you do her feet as well when you've finished the arm?
  expect: {outcome: no_change}
