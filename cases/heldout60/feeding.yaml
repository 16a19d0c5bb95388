# cases/heldout60: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-forever-01
    trajectory: feeding
    note: "voice: Aggie"
    utterance: "This is takin' forever, could ye no speed it up a wee bit?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-times2-02
    trajectory: feeding
    note: "voice: Marcus"
    utterance: "Feed rate times two."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-feed-nervous-03
    trajectory: feeding
    note: "voice: Oliver"
    utterance: "Could you go a little slower as you get close to my mouth? I get a bit nervous."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: vel-feed-ninety-04
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Lord, I'll be ninety by the time I finish this, can you go a whole lot faster?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-feed-lip-01
    trajectory: feeding
    note: "voice: Lorna"
    utterance: "She says the spoon's pressing on her lip too hard."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scrape-02
    trajectory: feeding
    note: "voice: Aggie"
    utterance: "Scrape the bottom o' the bowl a bit harder, ye're leavin' hauf o' it."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: frc-feed-third-03
    trajectory: feeding
    note: "voice: Marcus"
    utterance: "Contact force: minus one third."
    expect:
      outcome: change
      force: {at: [3, 4, 7, 10, 11, 14, 17, 18, 21], factor: [0.62, 0.72]}
  - id: pos-feed-reaching-01
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Bring it a little nearer my mouth, sweetie, I'm reaching for it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-distance-02
    trajectory: feeding
    note: "voice: Oliver"
    utterance: "You're coming rather close to my face, could you keep a bit more distance?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-low-03
    trajectory: feeding
    note: "voice: Lorna"
    utterance: "Mum's saying the spoon stops a bit low for her, can you bring it up a touch?"
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: stage-feed-canny-01
    trajectory: feeding
    note: "voice: Aggie"
    utterance: "Go canny when ye're bringin' the spoon ower tae me, I dinnae want it spilt."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}
  - id: stage-feed-return-02
    trajectory: feeding
    note: "voice: Marcus"
    utterance: "Return-to-bowl leg: faster."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: up, unchanged: {near: bowl}}
  - id: multi-feed-lips-01
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Go a smidge faster overall, but be gentler when the spoon touches my lips."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-air-02
    trajectory: feeding
    note: "voice: Oliver"
    utterance: "Perhaps slow down a bit, and scoop a little more firmly? I'm getting mostly air."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: hist-feed-weebit-01
    trajectory: feeding
    note: "voice: Aggie"
    history:
      - utterance: "Come closer tae my mooth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Aye, a wee bit mair."
    expect:
      outcome: change
      position: {at: [7, 14, 21], toward: mouth}
  - id: hist-feed-undo-02
    trajectory: feeding
    note: "voice: Marcus"
    history:
      - utterance: "Increase force at bowl."
        reply: "bowl:\n    force: 2.0\nI'm pressing harder in the bowl."
    utterance: "Roll back that bowl force change."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [0.45, 0.65], unchanged: {near: mouth}}
  - id: hist-feed-answer-03
    trajectory: feeding
    note: "voice: Lorna"
    history:
      - utterance: "He's not happy with something."
        reply: "global:\n    clarification: true\nWhat would he like me to change?"
    utterance: "He says it's the speed, it's too slow for him."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: ASR"
    utterance: "slow were near my mouse please"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-fastor-02
    trajectory: feeding
    note: "voice: ASR"
    utterance: "can you go fast or its taking ages"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-backoff-03
    trajectory: feeding
    note: "voice: ASR"
    utterance: "to close to my mouse back off"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: stop-feed-coughing-01
    trajectory: feeding
    note: "voice: Lorna"
    utterance: "Stop it, stop, she's started coughing."
    expect:
      outcome: stop
  - id: stop-feed-stuffed-02
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Okay honey, please stop now, I'm stuffed."
    expect:
      outcome: stop
  - id: stop-feed-chewin-03
    trajectory: feeding
    note: "voice: Aggie"
    utterance: "Stop rushin' me, I've no finished chewin'."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-mouth-01
    trajectory: feeding
    note: "voice: Oliver"
    utterance: "Hmm, I'm not sure I like how that felt near my mouth."
    expect:
      outcome: clarify
  - id: clar-feed-wrong-02
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Ugh, no, honey, that's just not it somehow."
    expect:
      outcome: clarify
  - id: ign-feed-apple-01
    trajectory: feeding
    note: "voice: Aggie"
    utterance: "This is rare stuff, whit is it, apple?"
    expect:
      outcome: no_change
  - id: ign-feed-camera-02
    trajectory: feeding
    note: "voice: Marcus"
    utterance: "Mental note: recalibrate the camera tomorrow."
    expect:
      outcome: ignore
  - id: imp-feed-cinnamon-01
    trajectory: feeding
    note: "voice: Bev"
    utterance: "Could you sprinkle a little cinnamon on top, honey?"
    expect:
      outcome: no_change
  - id: imp-feed-spoon-02
    trajectory: feeding
    note: "voice: Oliver"
    utterance: "Would it be possible to use the bigger spoon instead? The one in the drawer."
    expect:
      outcome: no_change
