# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-fartoo-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "Nay, that's far too slow, I'll be here all day."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-quick-02
    trajectory: feeding
    note: "voice: bob"
    utterance: "Whoa there, this is all going a little quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-feed-mouth-03
    trajectory: feeding
    note: "voice: maria"
    utterance: "Go slower when you're right at her mouth, she needs time to take it."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-lip-01
    trajectory: feeding
    note: "voice: bob"
    utterance: "You're pushing the spoon into my lip kinda hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    note: "voice: edna"
    utterance: "Push down a bit harder in the bowl, love, you're only getting half a spoonful."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-less-03
    trajectory: feeding
    note: "voice: priya"
    utterance: "Maybe, um, a little less pressure overall? I think?"
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: pos-feed-closer-01
    trajectory: feeding
    note: "voice: bob"
    utterance: "Could you bring it in closer to my mouth? I can't quite reach it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-face-02
    trajectory: feeding
    note: "voice: maria"
    utterance: "Don't come so close to her face, it frightens her."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-lower-03
    trajectory: feeding
    note: "voice: edna"
    utterance: "Hold it a tad lower, love, I can't see over it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: pos-feed-bowl-04
    trajectory: feeding
    note: "voice: raj"
    utterance: "Get nearer the bowl when scooping."
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  - id: stage-feed-uptrip-01
    trajectory: feeding
    note: "voice: priya"
    utterance: "Could you, um, go a bit slower when you're bringing the spoon up to me? Sorry."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [0.6, 0.95], unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-backtrip-02
    trajectory: feeding
    note: "voice: edna"
    utterance: "On the way back to the bowl you can get a move on, love."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: multi-feed-slowcloser-01
    trajectory: feeding
    note: "voice: bob"
    utterance: "Slow down a bit and come a little closer to my mouth, if you would."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-quickgentle-02
    trajectory: feeding
    note: "voice: maria"
    utterance: "He'd like it quicker, and be gentler with the spoon at his mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: hist-feed-still-01
    trajectory: feeding
    note: "voice: edna"
    history:
      - utterance: "Go slower, love."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "A touch slower still."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-feed-answer-02
    trajectory: feeding
    note: "voice: priya"
    history:
      - utterance: "Hmm, that's no good."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Oh, um, it's bumping my lips, could it stay back a little?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-scrap-03
    trajectory: feeding
    note: "voice: bob"
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Ah, scrap that, way too close now."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-same-04
    trajectory: feeding
    note: "voice: maria"
    history:
      - utterance: "Faster on the way back down to the bowl."
        reply: "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n    velocity: 2.0\nwaypoint 15:\n    velocity: 2.0\nwaypoint 16:\n    velocity: 2.0\nwaypoint 22:\n    velocity: 2.0\nI'm going faster on the way back to the bowl."
    utterance: "And the same going up to her, please."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: gerald"
    utterance: "your getting to close to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-toofast-02
    trajectory: feeding
    note: "voice: gerald"
    utterance: "the spoons coming two fast"
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down}
  - id: asr-feed-quicker-03
    trajectory: feeding
    note: "voice: gerald"
    utterance: "can you go a tad quick her im getting board"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-feed-full-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "Stop, love, I'm full up."
    expect:
      outcome: stop
  - id: stop-feed-cough-02
    trajectory: feeding
    note: "voice: priya"
    utterance: "Sorry, can you stop? I think I need to cough."
    expect:
      outcome: stop
  - id: stop-feed-rushing-03
    trajectory: feeding
    note: "voice: bob"
    utterance: "Hey, stop rushing me, I'm still chewing over here."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-unhappy-01
    trajectory: feeding
    note: "voice: maria"
    utterance: "She doesn't look too happy with that."
    expect:
      outcome: clarify
  - id: clar-feed-dislike-02
    trajectory: feeding
    note: "voice: edna"
    utterance: "Ooh, I don't like that, love."
    expect:
      outcome: clarify
  - id: ign-feed-applesauce-01
    trajectory: feeding
    note: "voice: bob"
    utterance: "Mmm, this applesauce is actually pretty good."
    expect:
      outcome: ignore
  - id: ign-feed-physio-02
    trajectory: feeding
    note: "voice: priya"
    utterance: "Sorry, what time is the physio coming today?"
    expect:
      outcome: no_change
  - id: imp-feed-sugar-01
    trajectory: feeding
    note: "voice: edna"
    utterance: "Can you put a drop more sugar on it, love?"
    expect:
      outcome: no_change
