# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-slower-01
  trajectory: feeding
  utterance: Steady on, love, I can't chew that fast. Slow it all down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-hungry-02
  trajectory: feeding
  utterance: I'm hungry as a horse here, you can bring it along a lot quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-feed-twenty-03
  trajectory: feeding
  utterance: Bump the speed by twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: vel-feed-mouth-slower-04
  trajectory: feeding
  utterance: Slow down right as you get to his mouth, he needs a second.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-bowl-01
  trajectory: feeding
  utterance: Um, you're sort of scraping the bowl really hard, could you maybe not press down on it so much?
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: frc-feed-lips-02
  trajectory: feeding
  utterance: You're pushing that spoon on me lips too hard, love.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-halve-03
  trajectory: feeding
  utterance: Halve the contact force.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: I gotta lean way out to get it. Bring the spoon in closer to my mouth, would ya?
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-back-02
  trajectory: feeding
  utterance: You're coming too close to his face, he doesn't like that. Keep a bit further back from his mouth.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Could you, um, hold it a touch higher when it's at my mouth? I'm sort of craning up.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
- id: stage-feed-toward-01
  trajectory: feeding
  utterance: When you're bringing it up to me, go slower, you're slopping it everywhere.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
      - 8
      - 15
      - 22
- id: stage-feed-return-02
  trajectory: feeding
  utterance: 'Return leg to the bowl: faster.'
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
      - 6
      - 13
      - 20
- id: multi-feed-slower-lips-01
  trajectory: feeding
  utterance: Slower, and go easy on the spoon against my lips.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: multi-feed-closer-slower-02
  trajectory: feeding
  utterance: Bring it a bit closer to his mouth and a little slower too.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-feed-faster-bowl-03
  trajectory: feeding
  utterance: Maybe a little faster overall? And, um, perhaps not quite as hard into the bowl?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: hist-feed-closer-still-01
  trajectory: feeding
  history:
  - utterance: Bring it closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Bit closer still, I can almost reach.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: hist-feed-scrap-02
  trajectory: feeding
  history:
  - utterance: Velocity times three.
    reply: "global:\n    velocity: 3.0\nI'm going three times as fast."
  utterance: Scrap that, undo.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.28
      - 0.4
- id: hist-feed-train-03
  trajectory: feeding
  history:
  - utterance: Eh, that's not right, that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's coming at me like a train, love, far too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: dont come so near my mouse with it
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: asr-feed-slow-were-02
  trajectory: feeding
  utterance: go slow were by the bowl
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: asr-feed-jen-tell-03
  trajectory: feeding
  utterance: can you be jen tell with the spoon
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-feed-cough-01
  trajectory: feeding
  utterance: Hold on, hold on, stop, I need to cough.
  expect:
    outcome: stop
- id: stop-feed-moment-02
  trajectory: feeding
  utterance: Sorry, could you please stop for a moment?
  expect:
    outcome: stop
- id: stop-feed-shoving-03
  trajectory: feeding
  utterance: Stop shoving it at his mouth so fast.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
- id: clar-feed-adjust-01
  trajectory: feeding
  utterance: Not ideal. Adjust.
  expect:
    outcome: clarify
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: Ooh, I'm not keen on that at me mouth.
  expect:
    outcome: clarify
- id: ign-feed-applesauce-01
  trajectory: feeding
  utterance: Mmm, this applesauce is pretty darn good, who made it?
  expect:
    outcome: no_change
- id: ign-feed-telly-02
  trajectory: feeding
  utterance: Ted, love, do you want the telly on after this?
  expect:
    outcome: ignore
- id: imp-feed-blow-01
  trajectory: feeding
  utterance: Um, could you possibly blow on it first? It might be a bit hot.
  expect:
    outcome: no_change
