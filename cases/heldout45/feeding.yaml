# cases/heldout45: held-back set, never tune on it (see README.md)

cases:
  - id: vel-feed-faster-01
    trajectory: feeding
    utterance: "I'm gonna be here all day at this rate, can you speed it up some?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-slower-02
    trajectory: feeding
    utterance: "Slow it right down for him, he takes ages to chew."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-much-03
    trajectory: feeding
    utterance: "Eeh, it's like waiting for Christmas, love, go a lot quicker."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-mouth-04
    trajectory: feeding
    utterance: "Um, maybe slower just when it's right at my mouth? The rest is fine."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: "Less force on the lips."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    utterance: "You gotta push down into the bowl harder, you're barely getting anything on the spoon."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-heavy-03
    trajectory: feeding
    utterance: "You're ever so heavy-handed with that spoon, love, lighter all round."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: pos-feed-nearer-01
    trajectory: feeding
    utterance: "Fetch it in a bit closer to me gob, love, I'm having to stretch."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    utterance: "Whoa, you're kinda right up in my face there, back it off a little from my mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-lift-03
    trajectory: feeding
    utterance: "Lift the spoon up a little bit, it's catching his chin."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-tomouth-01
    trajectory: feeding
    utterance: "Could you, um, maybe go slower on the way up to my mouth? I get a bit nervous."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18, 8, 15, 22]}
  - id: stage-feed-return-02
    trajectory: feeding
    utterance: "Return to the bowl faster."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [3, 4, 10, 11, 17, 18, 6, 13, 20]}
  - id: multi-feed-01
    trajectory: feeding
    utterance: "Slow down a bit overall, and honestly come a little closer to my mouth, I keep having to lean."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-02
    trajectory: feeding
    utterance: "Go a bit quicker getting to me, and not so hard with the spoon on me lips."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-less-01
    trajectory: feeding
    history:
      - utterance: "Can you be a bit slower for her?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Hmm, a smidge less than that, actually, she says it's a bit too slow now."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.55]}
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
      - utterance: "Closer to the mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Scrap that last adjustment."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-meant-03
    trajectory: feeding
    history:
      - utterance: "Um, a little slower at the bowl maybe?"
        reply: "bowl:\n    velocity: 1/1.5\nI'm slowing down a little at the bowl."
    utterance: "Oh, sorry, no, I meant at my mouth, not the bowl."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
  - id: asr-feed-01
    trajectory: feeding
    utterance: "go slow her when your by my mouse"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-02
    trajectory: feeding
    utterance: "come close sir to my mouth"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-03
    trajectory: feeding
    utterance: "can't you go fast her please this is taking for ever"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-feed-01
    trajectory: feeding
    utterance: "Hold on, stop, she's gone into a coughing fit."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    utterance: "stop please stop"
    expect:
      outcome: stop
  - id: stop-feed-notstop-03
    trajectory: feeding
    utterance: "Stop rushing the spoon at me, would you, I'm not going anywhere."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: clar-feed-01
    trajectory: feeding
    utterance: "Eeh, I'm not right sure about that, love."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    utterance: "Hmm, something about the mouth part isn't quite... I don't know."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    utterance: "Mm, this applesauce is pretty darn good actually."
    expect:
      outcome: ignore
  - id: ign-feed-02
    trajectory: feeding
    utterance: "Dad, your programme's on at seven, we'll be done by then."
    expect:
      outcome: ignore
  - id: imp-feed-01
    trajectory: feeding
    utterance: "Switch the spoon for a fork."
    expect:
      outcome: no_change
  - id: imp-feed-02
    trajectory: feeding
    utterance: "Can you warm it up first, love, it's gone stone cold."
    expect:
      outcome: no_change
