# cases/heldout29: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'scratching'
cases:
  - id: vel-scr-faster-01
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "Goodness, you're going at a snail's pace, honey, you can go much faster than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-halve-02
    trajectory: scratching
    note: "voice: terse lab engineer"
    utterance: "Halve the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-scr-wrist-03
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    utterance: "Ease up on the pace round me wrist, it's making me dizzy watching."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: [1, 14]}
  - id: frc-scr-harder-01
    trajectory: scratching
    note: "voice: carer speaking for the person"
    utterance: "Dad says you're not really reaching the itch, can you dig in harder?"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-tiny-02
    trajectory: scratching
    note: "voice: hesitant hedger"
    utterance: "Could you ease off the pressure just a tiny bit? Only a tiny bit, sorry."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.97]}
  - id: frc-scr-double-03
    trajectory: scratching
    note: "voice: terse lab engineer"
    utterance: "Force times two."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  - id: frc-scr-rough-04
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "Ouch, honey, that's way too rough on my skin."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: pos-scr-up-01
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    utterance: "It's further up where it itches, love, up towards me elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-02
    trajectory: scratching
    note: "voice: hesitant hedger"
    utterance: "Um, could you maybe move off the wrist bone a little? It's kind of bony there."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-down-03
    trajectory: scratching
    note: "voice: carer speaking for the person"
    utterance: "She says the itchy bit is lower down, nearer her wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: stage-scr-approach-01
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "You don't need to creep in so slowly before you start scratching, you can come in quicker."
    expect:
      outcome: change
      velocity: {at: [2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retreat-02
    trajectory: scratching
    note: "voice: terse lab engineer"
    utterance: "Exit motion slower. Retract at half speed."
    expect:
      outcome: change
      velocity: {at: [13], factor: [0.45, 0.55], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-fast-hard-01
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "Could you go faster and a good bit harder? That's what it needs, honey."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-hedge-02
    trajectory: scratching
    note: "voice: hesitant hedger"
    utterance: "Maybe a touch quicker, I guess, but, um, a little lighter with the pressure?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-scr-carer-03
    trajectory: scratching
    note: "voice: carer speaking for the person"
    utterance: "He'd like it firmer, and move up toward his elbow, that's where the itch is."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: hist-scr-less-01
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh, that's too much now, back off a touch."
    expect:
      outcome: change
      force: {at: all, factor: [0.5, 0.95]}
  - id: hist-scr-otherway-02
    trajectory: scratching
    note: "voice: terse lab engineer"
    history:
      - utterance: "Move toward my wrist."
        reply: "left wrist:\n    attract: 2.0\nI'm moving closer to your wrist."
    utterance: "Wrong direction. Other way."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: hist-scr-answer-03
    trajectory: scratching
    note: "voice: chatty American retiree"
    history:
      - utterance: "Hmm, that's a funny feeling."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Oh, it's just that you're whizzing back and forth so fast, slow it down."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down}
  - id: asr-scr-faster-01
    trajectory: scratching
    note: "voice: badly recognised speech"
    utterance: "can you scratch a bit fast or"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-scr-harder-02
    trajectory: scratching
    note: "voice: badly recognised speech"
    utterance: "little hard her please it still itchy"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-elbow-03
    trajectory: scratching
    note: "voice: badly recognised speech"
    utterance: "move up tour my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    utterance: "Right, that's grand, the itch has gone, you can stop now, love."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    note: "voice: hesitant hedger"
    utterance: "Sorry, could you, um, stop? Please stop."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "Honey, stop rushing like that, there's no fire."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: terse lab engineer"
    utterance: "That's not it. Something's off."
    expect:
      outcome: clarify
  - id: clar-scr-wrist-02
    trajectory: scratching
    note: "voice: hesitant hedger"
    utterance: "Hm, I don't know, it's my wrist, it just feels sort of... weird?"
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: chatty American retiree"
    utterance: "I've had this eczema since I was a little girl in Ohio, you know."
    expect:
      outcome: ignore
  - id: ign-scr-02
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    utterance: "Did you see the rugby on Saturday? Shocking, it were."
    expect:
      outcome: no_change
  - id: imp-scr-back-01
    trajectory: scratching
    note: "voice: older Yorkshire woman"
    utterance: "Can you do me back instead, love? It's itching summat rotten."
    expect:
      outcome: no_change
