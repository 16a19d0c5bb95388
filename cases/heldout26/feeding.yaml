# cases/heldout26: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-01
    trajectory: feeding
    note: "frail older person"
    utterance: "Quicker. I'm starving."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-02
    trajectory: feeding
    note: "chatty retired woman; mentions the mouth, but the change is global"
    utterance: "I've been sat here with my mouth open like a baby bird waiting for that spoon, you could go a good bit faster, I won't choke, I promise."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-03
    trajectory: feeding
    note: "younger disabled person, American, precise"
    utterance: "Triple the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.85, 3.05]}
  - id: vel-feed-04
    trajectory: feeding
    note: "family member"
    utterance: "He's a slow eater, so could you slow it down just a little?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-feed-01
    trajectory: feeding
    note: "younger disabled person"
    utterance: "The spoon's pressing into my lips harder than it needs to."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-02
    trajectory: feeding
    note: "nurse"
    utterance: "Press down a bit more in the bowl when you scoop, half the soup's staying behind."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.6], unchanged: {near: mouth}}
  - id: pos-feed-01
    trajectory: feeding
    note: "younger disabled person, precise"
    utterance: "Bring the spoon closer to my mouth; I have to lean forward to reach it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-02
    trajectory: feeding
    note: "frail older person"
    utterance: "Too close to my face."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-03
    trajectory: feeding
    note: "family member; a raise of the spoon"
    utterance: "Can you hold it a little higher? It keeps ending up at her chin."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-01
    trajectory: feeding
    note: "chatty retired woman; the trip to the mouth"
    utterance: "Could you come up to my mouth a bit slower, dear? It's when you bring the spoon across, I always worry it'll spill down my front."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-02
    trajectory: feeding
    note: "nurse; the trip back to the bowl"
    utterance: "You can speed up going back to the bowl."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: stage-feed-03
    trajectory: feeding
    note: "family member; final retreat"
    utterance: "Once she's had the last spoonful, you can head off a bit quicker."
    expect:
      outcome: change
      velocity: {at: [23], factor: up, unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]}
  - id: multi-feed-01
    trajectory: feeding
    note: "frail older person"
    utterance: "Quicker, and don't shove it in so hard."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down}
  - id: multi-feed-02
    trajectory: feeding
    note: "family member"
    utterance: "Go a little faster and bring it closer to her mouth, she can't lean forward."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-03
    trajectory: feeding
    note: "chatty retired woman"
    utterance: "Goodness, slow down a touch and don't come right up in my face like that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-01
    trajectory: feeding
    note: "younger disabled person; follow-up"
    history:
      - utterance: "Faster please."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Even faster than that, if you can."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-feed-02
    trajectory: feeding
    note: "younger disabled person, precise; partial undo"
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Hmm, slightly less than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-feed-03
    trajectory: feeding
    note: "frail older person; the other way"
    history:
      - utterance: "Bring it closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "No, other way. Too close."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-04
    trajectory: feeding
    note: "chatty retired woman; answer to the clarifying question"
    history:
      - utterance: "That's not how I like it at all."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Well, it's far too slow, I'll be here till midnight."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: asr-feed-01
    trajectory: feeding
    note: "speech recognition, noisy room: mouth"
    utterance: "can you come nearer my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-02
    trajectory: feeding
    note: "speech recognition, noisy room: speed up"
    utterance: "can you speed of a bit i'm hungry"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-feed-03
    trajectory: feeding
    note: "speech recognition, noisy room: too fast"
    utterance: "its going to fast for me"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-feed-01
    trajectory: feeding
    note: "frail older person; explicit stop"
    utterance: "Stop. I'm full."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    note: "speech recognition, noisy room; explicit stop"
    utterance: "stop i'm coughing stop"
    expect:
      outcome: stop
  - id: stop-feed-03
    trajectory: feeding
    note: "nurse, British idiom; not a stop"
    utterance: "You can stop dawdling with that spoon."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: clar-feed-01
    trajectory: feeding
    note: "younger disabled person; unclear"
    utterance: "That wasn't quite right."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    note: "family member; unclear, names a landmark"
    utterance: "Something's not right with the spoon near her mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    note: "chatty retired woman; small talk"
    utterance: "Mm, this soup's lovely, is it leek and potato?"
    expect:
      outcome: ignore
  - id: imp-feed-01
    trajectory: feeding
    note: "younger person, American; no other dish in the scene"
    utterance: "Can I get some of the pudding from the other dish?"
    expect:
      outcome: no_change
