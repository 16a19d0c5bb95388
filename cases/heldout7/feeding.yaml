# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: Can we get a move on? I'll be here till dinner at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-feed-02
  trajectory: feeding
  utterance: A tiny bit quicker with the spoon, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-03
  trajectory: feeding
  utterance: Woah, that came at me much too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-feed-04
  trajectory: feeding
  utterance: You could go three times as fast honestly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.8
      - 3.1
- id: vel-feed-05
  trajectory: feeding
  utterance: Slow down a touch when you're scooping it up.
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: mouth
- id: vel-feed-06
  trajectory: feeding
  utterance: I'm a slow chewer, could you give me a bit more time between bites?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-07
  trajectory: feeding
  utterance: Hurry it up in the bowl, you don't need to be so careful there.
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
- id: frc-feed-01
  trajectory: feeding
  utterance: You're jabbing the spoon against my lips, lighter please.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-02
  trajectory: feeding
  utterance: Dig into the bowl a bit harder, you're only getting half a spoonful.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
- id: frc-feed-03
  trajectory: feeding
  utterance: Everything a bit softer, please, it's all a little rough.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-feed-04
  trajectory: feeding
  utterance: Don't scrape the bottom of the bowl so hard, it's making a racket.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: frc-feed-05
  trajectory: feeding
  utterance: Press the spoon on my bottom lip a little more so I can get it off.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: up
      unchanged:
        near: bowl
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring it a little closer, I'm having to lean right forward.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: That's a bit too near my face, back off a little.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: Come right up to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-04
  trajectory: feeding
  utterance: Don't poke it so far into my mouth, keep it back a bit.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-05
  trajectory: feeding
  utterance: Stay nearer the middle of the bowl when you scoop.
  expect:
    outcome: change
    position:
      at:
        near: bowl
      toward: bowl
- id: stage-feed-01
  trajectory: feeding
  utterance: Go slower as you lift it up to me, it keeps spilling.
  expect:
    outcome: change
    velocity:
      at: &id001
      - 6
      - 13
      - 20
      factor: down
      unchanged: &id002
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
- id: stage-feed-02
  trajectory: feeding
  utterance: Going back down to the bowl you can be quicker.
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
- id: stage-feed-03
  trajectory: feeding
  utterance: Speed up a little on the way to my mouth.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor:
      - 1.05
      - 1.6
      unchanged: *id002
- id: multi-feed-01
  trajectory: feeding
  utterance: Quicker, and not so close to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: mouth
      away_from: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: Gentler at my lips and a bit slower overall.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-feed-03
  trajectory: feeding
  utterance: Much faster, and come closer to my mouth too.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
    position:
      at:
        near: mouth
      toward: mouth
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Faster, I'm starving.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Even more than that!
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Faster, I'm starving.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Ooh, that's too much now, tone it down a smidge.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: Further from my mouth.
    reply: "mouth:\n    attract: 1/2.0\nI'm staying further from your mouth."
  utterance: No, other way, I can't reach it now.
  expect:
    outcome: change
    position:
      at:
      - 7
      - 14
      - 21
      toward: mouth
- id: hist-feed-04
  trajectory: feeding
  history:
  - utterance: That's not how I want it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The spoon comes up to me too slowly, that's all.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged: *id002
- id: asr-feed-01
  trajectory: feeding
  utterance: come in closer to my mouse
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: go a bit fast or with the spoon
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-feed-03
  trajectory: feeding
  utterance: slow down near my mouth its spilling down my chin
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop! I've bitten my tongue.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, I'm full up now.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop shoving it at my mouth so hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: stop-feed-04
  trajectory: feeding
  utterance: Stop dawdling with the spoon, I'm hungry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-feed-05
  trajectory: feeding
  utterance: Stop it, stop it, that spoonful's far too hot!
  expect:
    outcome: stop
- id: clar-feed-01
  trajectory: feeding
  utterance: Erm, that's not quite how I like it.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's not right with how it's coming to my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: Mm, this soup's lovely, my daughter made it.
  expect:
    outcome: ignore
- id: ign-feed-02
  trajectory: feeding
  utterance: Did you catch the cricket on the radio this morning?
  expect:
    outcome: no_change
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you make the soup a bit warmer?
  expect:
    outcome: no_change
- id: imp-feed-02
  trajectory: feeding
  utterance: Feed me from the plate on the left instead.
  expect:
    outcome: no_change
