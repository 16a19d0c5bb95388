# cases/heldout46: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-faster-01
    trajectory: feeding
    utterance: "Buddy, at this rate my oatmeal's gonna be stone cold, can you hurry it up?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-slower-02
    trajectory: feeding
    utterance: "Slow down a lot, please, he needs more time to get ready for each spoonful."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-feed-mouth-03
    trajectory: feeding
    utterance: "Could you, maybe, come in a little slower right at my mouth? Only if it's no bother."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "You're shoving that spoon against me lips, love, not so hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    utterance: "Scoop force at the bowl: increase fifty percent."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.35, 1.6], unchanged: {near: mouth}}
  - id: frc-feed-gentle-03
    trajectory: feeding
    utterance: "Could you be gentler with him overall? He's very frail."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: pos-feed-closer-01
    trajectory: feeding
    utterance: "You're leaving the spoon way out there, bring it closer to my mouth, I can't reach."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    utterance: "Not so close to me mouth, love, you'll have me teeth out."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-bowl-03
    trajectory: feeding
    utterance: "Scoop deeper: move closer to the bowl."
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  - id: stage-feed-tomouth-01
    trajectory: feeding
    utterance: "Don't be in such a rush bringing it up to me, love, I'm not going anywhere."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-back-02
    trajectory: feeding
    utterance: "After I've got the food, you can zip on back to the bowl quicker, no sense hanging around."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: {near: bowl}}
  - id: stage-feed-start-03
    trajectory: feeding
    utterance: "First approach to the bowl: slower. Everything else unchanged."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 10, 11, 17, 18, 6, 13, 20]}
  - id: multi-feed-01
    trajectory: feeding
    utterance: "He'd like it slower on the trip over from the bowl, and not so much pressure on his lips."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Speed the whole thing up a good bit, and scrape that bowl harder, I'm leaving half of it behind."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.5, 3.0]}
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: hist-feed-otherway-01
    trajectory: feeding
    history:
      - utterance: "Keep the spoon further from my mouth."
        reply: "mouth:\n    attract: 1/2.0\nI'm keeping the spoon further from your mouth."
    utterance: "Nay, t'other way, I can't reach it now."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, toward: mouth}
  - id: hist-feed-same-02
    trajectory: feeding
    history:
      - utterance: "Slower at the mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
    utterance: "Same at the bowl."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: hist-feed-undo-03
    trajectory: feeding
    history:
      - utterance: "Could you go faster?"
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Hmm, actually, sorry, could you just forget I said that?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: asr-feed-01
    trajectory: feeding
    utterance: "you're too close to my mouse back off a bit"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-02
    trajectory: feeding
    utterance: "can you go slow or near my mouth"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-03
    trajectory: feeding
    utterance: "scoop more gently in the bowel please"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: asr-feed-04
    trajectory: feeding
    utterance: "go a bit quick her I'm star ving"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Please stop for a moment, he's started coughing."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    utterance: "Whoa whoa, stop right now, I've gotta sneeze."
    expect:
      outcome: stop
  - id: stop-feed-notstop-03
    trajectory: feeding
    utterance: "Could you maybe stop going so fast? It's a bit much for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Ooh, I don't like that one bit."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "Something's off with the mouth approach."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    utterance: "Mmm, that's some good applesauce right there."
    expect:
      outcome: ignore
  - id: ign-feed-02
    trajectory: feeding
    utterance: "Open wide for me, Dad, that's it."
    expect:
      outcome: no_change
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Could you put a drop more honey on it, love?"
    expect:
      outcome: no_change
