# cases/heldout26: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-01
    trajectory: scratching
    note: "frail older person"
    utterance: "Bit slower."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-scr-02
    trajectory: scratching
    note: "younger disabled person, American"
    utterance: "Could you go twice as fast?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-scr-03
    trajectory: scratching
    note: "chatty retired woman; complaint implying faster"
    utterance: "It's ever so slow, dear, I feel like I'm waiting all day for it to get anywhere, you could go a little quicker, you know."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: frc-scr-01
    trajectory: scratching
    note: "frail older person"
    utterance: "Harder, love. I can't hardly feel a thing."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-02
    trajectory: scratching
    note: "family member"
    utterance: "Dad says it's scratching too hard, it's leaving red marks on him."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-03
    trajectory: scratching
    note: "younger disabled person, precise"
    utterance: "Increase the pressure by fifty percent."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: pos-scr-01
    trajectory: scratching
    note: "younger disabled person, precise"
    utterance: "Move further up my forearm, toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-02
    trajectory: scratching
    note: "frail older person; up the arm from the wrist"
    utterance: "Bit higher up the arm."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-03
    trajectory: scratching
    note: "chatty retired woman; indirect position request"
    utterance: "Oh, the itch is more towards the middle of my forearm, dear, you're a bit close to my hand down there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-04
    trajectory: scratching
    note: "nurse"
    utterance: "Keep clear of the wrist itself, she's got a cannula in there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-scr-01
    trajectory: scratching
    note: "nurse; approach"
    utterance: "Come in slower, she startles easily."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-02
    trajectory: scratching
    note: "younger disabled person; retreat"
    utterance: "Retract faster once you've finished scratching."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-01
    trajectory: scratching
    note: "chatty retired woman"
    utterance: "That's nearly the spot, just a smidge further up towards my elbow and not quite so hard, it's a bit tender."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: multi-scr-02
    trajectory: scratching
    note: "younger disabled person, precise"
    utterance: "Faster and firmer, both just a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-scr-03
    trajectory: scratching
    note: "family member"
    utterance: "She'd like it slower, but it could be a bit harder than that."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-scr-01
    trajectory: scratching
    note: "frail older person; follow-up"
    history:
      - utterance: "Scratch a bit further up."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "Bit further yet."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], toward: left elbow}
  - id: hist-scr-02
    trajectory: scratching
    note: "nurse; partial undo"
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "That's too much for her, bring it back down a little."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-scr-03
    trajectory: scratching
    note: "younger disabled person; answer to the clarifying question"
    history:
      - utterance: "No, not like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're right on the wrist bone. I want it further up."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-04
    trajectory: scratching
    note: "chatty retired woman; undo"
    history:
      - utterance: "Slow down, would you."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually, forget I said that, it was better before."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  - id: asr-scr-01
    trajectory: scratching
    note: "speech recognition, noisy room: my elbow"
    utterance: "go higher up near mile bow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-02
    trajectory: scratching
    note: "speech recognition, noisy room: wrist"
    utterance: "not so hard on my rest"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: asr-scr-03
    trajectory: scratching
    note: "speech recognition, noisy room: faster"
    utterance: "can you go a little fast or please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: stop-scr-01
    trajectory: scratching
    note: "family member; explicit stop"
    utterance: "Okay, stop now, that's done the trick, thank you."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    note: "speech recognition, noisy room; explicit stop"
    utterance: "stop stop please stop"
    expect:
      outcome: stop
  - id: stop-scr-03
    trajectory: scratching
    note: "nurse; not a stop"
    utterance: "Stop rushing her, she's not going anywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-scr-01
    trajectory: scratching
    note: "younger person, American; unclear complaint"
    utterance: "Eh, that's not really doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    note: "frail older person; unclear"
    utterance: "Mm. No. Not there."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    note: "frail older person; small talk"
    utterance: "Is it nearly teatime?"
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    note: "chatty retired woman; the ear is not in the scene"
    utterance: "Ooh, and my ear's itching something terrible now, could you get that for me after?"
    expect:
      outcome: no_change
