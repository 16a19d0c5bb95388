# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Ooh, you're going at it like the clappers, love. Slow yourself down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: 'voice: Edna (older Yorkshire woman)'
- id: vel-bath-pct-02
  trajectory: bathing
  utterance: Twenty percent more speed on this run, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: 'voice: Raj (terse lab engineer)'
- id: vel-bath-elbow-03
  trajectory: bathing
  utterance: Um, I wonder, could you maybe go a little slower just around my elbow? If that's alright.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.55, 0.95]
      unchanged: {near: left wrist}
  note: 'voice: Fiona (hedges a lot)'
- id: frc-bath-giveover-01
  trajectory: bathing
  utterance: Give over pressing that hard, pet, you'll have the skin off me.
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Edna (older Yorkshire woman)'
- id: frc-bath-firm-02
  trajectory: bathing
  utterance: You know, I can honestly barely feel that cloth at all, you could really put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: 'voice: Hank (chatty American)'
- id: frc-bath-wrist-03
  trajectory: bathing
  utterance: Go easy on the wrist, it's the one I broke last winter.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: frc-bath-elbow-04
  trajectory: bathing
  utterance: 'Contact force at the elbow: double it.'
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [1.7, 2.3]
      unchanged: {near: left wrist}
  note: 'voice: Raj (terse lab engineer)'
- id: pos-bath-shoulder-01
  trajectory: bathing
  utterance: Could you keep going a little past the elbow, up toward my shoulder? That top part never gets washed properly.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: 'voice: Hank (chatty American)'
- id: pos-bath-lower-02
  trajectory: bathing
  utterance: Perhaps don't go quite so far up? Stay a bit lower on the arm, maybe.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
  note: 'voice: Fiona (hedges a lot)'
- id: pos-bath-wristroom-03
  trajectory: bathing
  utterance: Don't come so close to me wrist, pet, give it a bit of room.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: 'voice: Edna (older Yorkshire woman)'
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: He gets a bit startled when you come at him at the start, could you come in slower to begin with?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: stage-bath-retreat-02
  trajectory: bathing
  utterance: Retreat phase can be faster. Contact phase as is.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
  note: 'voice: Raj (terse lab engineer)'
- id: multi-bath-slowsoft-01
  trajectory: bathing
  utterance: Slower and softer, love, I'm not a kitchen floor.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
  note: 'voice: Edna (older Yorkshire woman)'
- id: multi-bath-mixed-02
  trajectory: bathing
  utterance: Okay so here's the thing, you can speed the whole thing up a bit, but when you get to my elbow go lighter, it's kind of sensitive there.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Hank (chatty American)'
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - {utterance: 'Maybe press a little harder?', reply: "global:\n    force: 1.3\nI'm pressing a little harder."}
  utterance: Hmm, yes, maybe a tiny bit more than that, even.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Fiona (hedges a lot)'
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - {utterance: She'd like you to go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Oh no, that's far too slow for her now, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: hist-bath-clar-03
  trajectory: bathing
  history:
  - {utterance: That's no right at my elbow., reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"}
  utterance: It's rubbing too hard there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Dougie (older Scot, often misrecognised)'
- id: hist-bath-meant-04
  trajectory: bathing
  history:
  - {utterance: Reduce force at the wrist., reply: "left wrist:\n    force: 1/2.0\nI'm halving the force at your wrist."}
  utterance: Correction, I meant the elbow. Wrist was fine.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: 'voice: Raj (terse lab engineer)'
- id: asr-bath-gentle-01
  trajectory: bathing
  utterance: lighter on my rest please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: wrist'
- id: asr-bath-faster-02
  trajectory: bathing
  utterance: uh bit faster if you dont mind
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: faster'
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: slowdown round my elbow
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: 'voice: Dougie (older Scot, often misrecognised), ASR: elbow'
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, that's nipping me!
  expect: {outcome: stop}
  note: 'voice: Edna (older Yorkshire woman)'
- id: stop-bath-02
  trajectory: bathing
  utterance: Hey, can you stop for a sec? I gotta sneeze.
  expect: {outcome: stop}
  note: 'voice: Hank (chatty American)'
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: Could you stop scrubbing her quite so hard?
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm. I'm not sure about that. It feels a bit... odd?
  expect: {outcome: clarify}
  note: 'voice: Fiona (hedges a lot)'
- id: clar-bath-02
  trajectory: bathing
  utterance: Whoa, okay, that's, uh, that's not what I was expecting at my wrist.
  expect: {outcome: clarify}
  note: 'voice: Hank (chatty American)'
- id: ign-bath-01
  trajectory: bathing
  utterance: Our Sandra's bringing the little 'uns round on Sunday.
  expect: {outcome: ignore}
  note: 'voice: Edna (older Yorkshire woman)'
- id: ign-bath-02
  trajectory: bathing
  utterance: Can somebody note the start time on the log sheet?
  expect: {outcome: no_change}
  note: 'voice: Raj (terse lab engineer)'
- id: imp-bath-01
  trajectory: bathing
  utterance: Is there any way to warm the water up a touch? She's shivering.
  expect: {outcome: no_change}
  note: 'voice: Carol (carer speaking for her mum / husband / client)'
