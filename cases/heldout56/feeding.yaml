# cases/heldout56: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-teatime-01
    trajectory: feeding
    note: "voice: bev"
    utterance: "I'll be sat here till teatime at this rate, you can speed it up a good bit."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-swallow-02
    trajectory: feeding
    note: "voice: carol"
    utterance: "Could you slow it right down for him? He struggles to swallow."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-feed-nervous-03
    trajectory: feeding
    note: "voice: tom"
    utterance: "Maybe, um, a little slower when it's actually at my mouth? I get a bit nervous."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: vel-feed-double-04
    trajectory: feeding
    note: "voice: ravi"
    utterance: "Double the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: frc-feed-lips-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "You're shoving that spoon against me lips, love. Gentler."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scoop-02
    trajectory: feeding
    note: "voice: ravi"
    utterance: "Scoop with more force in the bowl, it's barely picking up any."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-soften-03
    trajectory: feeding
    note: "voice: bev"
    utterance: "Everything's pressing a touch too firmly, in the bowl and on my mouth, could you soften it all a little?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-feed-reach-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "I can't reach that, love, bring it nearer me mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-stayback-02
    trajectory: feeding
    note: "voice: tom"
    utterance: "I'm so sorry, it's just it comes a little too close to my face, could it stay back a bit from my mouth?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-deeper-03
    trajectory: feeding
    note: "voice: carol"
    utterance: "It's only skimming the top, can you go deeper into the bowl for her?"
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  - id: stage-feed-spill-01
    trajectory: feeding
    note: "voice: bev"
    utterance: "When you're bringing the spoon over from the bowl to me, could you slow that bit down? I keep thinking it's going to spill."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-return-02
    trajectory: feeding
    note: "voice: ravi"
    utterance: "Faster on the return trip to the bowl."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: multi-feed-lips-01
    trajectory: feeding
    note: "voice: carol"
    utterance: "He'd like it a bit quicker overall, but go gentler when it touches his lips."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-face-02
    trajectory: feeding
    note: "voice: edna"
    utterance: "Slow down, love, and don't come so close to me face."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-still-01
    trajectory: feeding
    note: "voice: tom"
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Hmm, maybe just slightly closer still?"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-forget-02
    trajectory: feeding
    note: "voice: bev"
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Oh no, that's far too slow now, forget I said anything, go back to how you were."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  - id: hist-feed-halfway-03
    trajectory: feeding
    note: "voice: ravi"
    history:
      - utterance: "Faster please."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Too much. Take it halfway back."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.85]}
  - id: hist-feed-answer-04
    trajectory: feeding
    note: "voice: edna"
    history:
      - utterance: "Oh, that's not right at all."
        reply: "global:\n    clarification: true\nWhat isn't right?"
    utterance: "It's all going far too quick for me, love."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.3, 0.6]}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: luis"
    utterance: "bring it close her to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-slowher-02
    trajectory: feeding
    note: "voice: luis"
    utterance: "can you slowed down when your at my mouth"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: asr-feed-softher-03
    trajectory: feeding
    note: "voice: luis"
    utterance: "less press sure on my lips please"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: stop-feed-enough-01
    trajectory: feeding
    note: "voice: tom"
    utterance: "Oh, um, could you stop, please? I think I've had enough."
    expect:
      outcome: stop
  - id: stop-feed-cough-02
    trajectory: feeding
    note: "voice: carol"
    utterance: "Stop it, stop, he's started coughing!"
    expect:
      outcome: stop
  - id: stop-feed-notstop-03
    trajectory: feeding
    note: "voice: bev"
    utterance: "You can stop bringing it right up to my lips, I'll lean forward for it myself."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: clar-feed-approach-01
    trajectory: feeding
    note: "voice: ravi"
    utterance: "Something's not right with how it lines up at the mouth."
    expect:
      outcome: clarify
  - id: clar-feed-jean-02
    trajectory: feeding
    note: "voice: edna"
    utterance: "Eh, that's not how our Jean does it."
    expect:
      outcome: clarify
  - id: ign-feed-applesauce-01
    trajectory: feeding
    note: "voice: bev"
    utterance: "Mm, this is the nice apple sauce, not that watery stuff they had last week."
    expect:
      outcome: ignore
  - id: ign-feed-throat-02
    trajectory: feeding
    note: "voice: tom"
    utterance: "Sorry, I was just clearing my throat."
    expect:
      outcome: ignore
  - id: imp-feed-sugar-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "Can you pop a bit of sugar on it, love?"
    expect:
      outcome: no_change
