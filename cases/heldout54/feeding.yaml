# cases/heldout54: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'feeding'; voices are named in each note
cases:
  - id: vel-feed-christmas-01
    trajectory: feeding
    note: "voice: Margaret"
    utterance: "I'll be sat here while Christmas at this rate, get a move on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-twice-02
    trajectory: feeding
    note: "voice: Gary"
    utterance: "Honestly, you could go twice as fast and I'd still be sitting here waiting."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-feed-hedge-03
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Would it be possible to, um, speed up a little? Only if it's safe, I mean."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-fedup-04
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Dad's getting fed up, it's far too slow for him."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-feed-lips-01
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Don't push the spoon against his lips so hard, please."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Double the force at the bowl."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.6, 2.2], unchanged: {near: mouth}}
  - id: frc-feed-firmer-03
    trajectory: feeding
    note: "voice: Margaret"
    utterance: "Tha's barely touchin' me lips, press it on a bit firmer."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: up, unchanged: {near: bowl}}
  - id: pos-feed-reach-01
    trajectory: feeding
    note: "voice: Gary"
    utterance: "Bring it in closer, I'm practically falling out of the chair reaching for it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-face-02
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Could you, um, not come quite so close to my face?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-nose-03
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Hold the spoon a bit lower for him, it keeps ending up by his nose."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: stage-feed-carry-01
    trajectory: feeding
    note: "voice: Gary"
    utterance: "The part where you carry it over to me could be quicker, the scooping's fine as is."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: up, unchanged: {near: bowl}}
  - id: stage-feed-swallow-02
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "He needs time to swallow, so don't rush back to the bowl after each spoonful."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: down, unchanged: [6, 13, 20]}
  - id: stage-feed-start-03
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Um, the very start, before you get to the bowl, could that part be a bit faster?"
    expect:
      outcome: change
      velocity: {at: [1], factor: up, unchanged: {near: mouth}}
  - id: multi-feed-lips-01
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Quicker, please, and don't press so hard on his lips."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-closer-02
    trajectory: feeding
    note: "voice: Gary"
    utterance: "Get it a bit closer to me, and speed things up while you're at it."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
      velocity: {at: all, factor: up}
  - id: hist-feed-touch-01
    trajectory: feeding
    note: "voice: Margaret"
    history:
      - utterance: "Faster, please."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Grand, a touch more an' we're there."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: hist-feed-toofar-02
    trajectory: feeding
    note: "voice: Rosa"
    history:
      - utterance: "Not so near his mouth, please."
        reply: "mouth:\n    attract: 1/2.0\nI'll stay further from his mouth."
    utterance: "Sorry, now it's too far, he can't reach, bring it back in a bit."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, toward: mouth}
  - id: hist-feed-spill-03
    trajectory: feeding
    note: "voice: Gary"
    history:
      - utterance: "Something's off with the spoon."
        reply: "global:\n    clarification: true\nWhat would you like me to change about the spoon?"
    utterance: "It's spilling, just slow the whole thing down."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-feed-mouse-01
    trajectory: feeding
    note: "voice: Walt"
    utterance: "bring it a bit closer to my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-quickher-02
    trajectory: feeding
    note: "voice: Walt"
    utterance: "you could go a little quick her now"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-feed-bowel-03
    trajectory: feeding
    note: "voice: Walt"
    utterance: "go slower in the bowel"
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-full-01
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Sorry, um, could you stop? I think I'm full."
    expect:
      outcome: stop
  - id: stop-feed-reseat-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Stop, I need to re-seat the spoon in the holder."
    expect:
      outcome: stop
  - id: stop-feed-rushing-03
    trajectory: feeding
    note: "voice: Gary"
    utterance: "Stop rushing everything so much, I'm not going anywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-weird-01
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Um, it's just, I don't know, it feels a bit weird?"
    expect:
      outcome: clarify
  - id: clar-feed-spoonbusiness-02
    trajectory: feeding
    note: "voice: Margaret"
    utterance: "Eh, I don't know about this spoon business."
    expect:
      outcome: clarify
  - id: ign-feed-applesauce-01
    trajectory: feeding
    note: "voice: Gary"
    utterance: "Mmm, now that's good applesauce."
    expect:
      outcome: ignore
  - id: ign-feed-log-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Note for the log: trial three started at fourteen hundred."
    expect:
      outcome: ignore
  - id: imp-feed-water-01
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Could you give him a sip of water instead?"
    expect:
      outcome: no_change
