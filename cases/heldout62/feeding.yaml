# cases/heldout62: held-back set, never tune on it (see README.md)
# Part A, built-in scenario feeding. Voices: Morag, Dev, Linda, Bernie, Priya, Ray (see note: on each case).
cases:
  - id: vel-feed-hurry-01
    trajectory: feeding
    note: voice Morag
    utterance: "Ye're awfy slow wi' that spoon, could ye hurry it up a wee bit?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-number-02
    trajectory: feeding
    note: voice Dev
    utterance: "Speed times three, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.8, 3.05]}
  - id: vel-feed-mouth-03
    trajectory: feeding
    note: voice Linda
    utterance: "Could you slow down when you get near her mouth? She's a bit nervous."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: vel-feed-twice-04
    trajectory: feeding
    note: voice Priya
    utterance: "Um, is it possible to go maybe twice as fast? Sorry."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: frc-feed-lips-01
    trajectory: feeding
    note: voice Priya
    utterance: "Um, you're kind of pushing the spoon against my lips a bit hard? Maybe softer there."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    note: voice Bernie
    utterance: "You're barely scooping anything up. Dig that spoon into the bowl harder, would ya?"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-third-03
    trajectory: feeding
    note: voice Dev
    utterance: "Cut the force by a third."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.72]}
  - id: pos-feed-closer-01
    trajectory: feeding
    note: voice Bernie
    utterance: "Bring it in closer to my mouth, I'm practically leaning out of the chair here."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    note: voice Linda
    utterance: "Not so close to her face, please, keep the spoon back from her mouth a bit."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    trajectory: feeding
    note: voice Morag
    utterance: "Hold it a wee bit higher, hen, I'm sitting up now."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-toward-01
    trajectory: feeding
    note: voice Priya
    utterance: "Could you maybe go a bit slower on the way up to my mouth? I get a little anxious."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [0.55, 0.95], unchanged: [3, 4, 10, 11, 17, 18, 8, 15, 22]}
  - id: stage-feed-back-02
    trajectory: feeding
    note: voice Bernie
    utterance: "Once I've got the food, you can scoot back to the bowl a lot quicker, no need to hang about."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: [1.8, 3.0], unchanged: [3, 4, 10, 11, 17, 18, 6, 13, 20]}
  - id: multi-feed-slowgentle-01
    trajectory: feeding
    note: voice Linda
    utterance: "Can you go a little slower overall, and be gentler when the spoon touches her lips?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.55, 0.95]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-terse-02
    trajectory: feeding
    note: voice Dev
    utterance: "Approach mouth closer. Reduce speed thirty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.67, 0.73]}
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-otherway-01
    trajectory: feeding
    note: voice Morag
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Naw, the other way, that's too close."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-smidge-02
    trajectory: feeding
    note: voice Bernie
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a bit."
    utterance: "That's better. A smidge more."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-feed-undo-03
    trajectory: feeding
    note: voice Priya
    history:
      - utterance: "Move further from my mouth."
        reply: "mouth:\n    attract: 1/2.0\nI'm keeping further from your mouth."
    utterance: "Oh, sorry, could you actually undo that? I can't reach it now."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, toward: mouth}
  - id: hist-feed-answer-04
    trajectory: feeding
    note: voice Linda
    history:
      - utterance: "Hmm, that's not great."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "She says it's the speed. It's too fast for her."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: voice Ray
    utterance: "bring the spoon nearer my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-slower-02
    trajectory: feeding
    note: voice Ray
    utterance: "go slow or with the spoon"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-bowel-03
    trajectory: feeding
    note: voice Ray
    utterance: "not so much force in the bowel"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-explicit-01
    trajectory: feeding
    note: voice Priya
    utterance: "Oh, um, stop, please stop, I think I'm going to cough."
    expect:
      outcome: stop
  - id: stop-feed-explicit-02
    trajectory: feeding
    note: voice Bernie
    utterance: "Hold it, hold it. Stop!"
    expect:
      outcome: stop
  - id: stop-feed-notstop-03
    trajectory: feeding
    note: voice Linda
    utterance: "Can you stop rushing her? It's far too fast for Mum."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.6]}
  - id: clar-feed-vague-01
    trajectory: feeding
    note: voice Bernie
    utterance: "Eh, I dunno, something about this isn't sitting right with me."
    expect:
      outcome: clarify
  - id: clar-feed-vague-02
    trajectory: feeding
    note: voice Morag
    utterance: "Och, that's no' right at all, that."
    expect:
      outcome: clarify
  - id: ign-feed-food-01
    trajectory: feeding
    note: voice Priya
    utterance: "Mm, this applesauce is actually really nice."
    expect:
      outcome: ignore
  - id: ign-feed-aside-02
    trajectory: feeding
    note: voice Linda
    utterance: "Mum, the nurse will be here at three, alright?"
    expect:
      outcome: ignore
  - id: imp-feed-hot-01
    trajectory: feeding
    note: voice Bernie
    utterance: "Can you blow on it first? It's way too hot."
    expect:
      outcome: no_change
