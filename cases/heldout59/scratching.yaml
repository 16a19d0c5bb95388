# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-shift-on-01
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "Go on, get a shift on, it's itching summat rotten."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: vel-scr-half-02
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Drop the speed to half, whole run."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.45, 0.55]}}
  - id: vel-scr-hedge-slower-03
    trajectory: scratching
    note: "voice: Priya"
    utterance: "I wonder if you could possibly slow down just slightly? It's a bit much, sorry."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}}
  - id: vel-scr-rattle-04
    trajectory: scratching
    note: "voice: Gerald"
    utterance: "You can rattle along a lot quicker than that, it's only an itch, I won't break."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.8, 3.0]}}
  - id: frc-scr-carer-dig-01
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "Dad says can you dig in a bit harder, he can't feel it through the hair on his arm."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 2.1]}}
  - id: frc-scr-ease-off-02
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "That's a bit sharp, love, ease off the pressure."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-scr-newtons-03
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Bring the force up to three newtons."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.4, 1.6]}}
  - id: pos-scr-halfway-elbow-01
    trajectory: scratching
    note: "voice: Gerald"
    utterance: "It's not really the wrist that's itchy, it's further up, about halfway to the elbow, if you could shift up there."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: pos-scr-hedge-higher-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "Could you maybe go a touch higher up my arm? I think the itch is just above where you are."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: pos-scr-lower-wristbone-03
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "Not so far towards me elbow, it's lower down where it itches, by the wrist bone."
    expect: {"outcome": "change", "position": {"at": [4, 6, 8, 10, 12], "toward": "left wrist"}}
  - id: pos-scr-carer-off-wrist-04
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "He'd like you to keep a bit further off his wrist, the skin's broken there."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "away_from": "left wrist"}}
  - id: stage-scr-approach-slow-01
    trajectory: scratching
    note: "voice: Dev"
    utterance: "Slower on the approach. Contact speed is fine."
    expect: {"outcome": "change", "velocity": {"at": [2], "factor": "down", "unchanged": {"near": "left wrist"}}}
  - id: stage-scr-nip-off-02
    trajectory: scratching
    note: "voice: Gerald"
    utterance: "Once you've done scratching and you're pulling away, you can nip off a lot smarter than that, no need to hang about."
    expect: {"outcome": "change", "velocity": {"at": [13, 14], "factor": [1.8, 3.0], "unchanged": {"near": "left wrist"}}}
  - id: multi-scr-daft-01
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "Harder and quicker, love, it's driving me daft."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}, "force": {"at": "all", "factor": "up"}}
  - id: multi-scr-hedge-slow-up-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "Um, could you go a little slower, and, er, maybe a bit further up towards my elbow too?"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}, "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: hist-scr-smidge-more-01
    trajectory: scratching
    note: "voice: Gerald"
    history:
      - utterance: "Up my arm a bit."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "That's more like it, and a smidge further still if you would."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: hist-scr-undo-02
    trajectory: scratching
    note: "voice: Maggie"
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Ooh no, that's too much now, go back to what you had."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.45, 0.56]}}
  - id: hist-scr-clar-answer-03
    trajectory: scratching
    note: "voice: Dev"
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Position. Target is more proximal, toward the elbow."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: asr-scr-firm-her-01
    trajectory: scratching
    note: "voice: Tom"
    utterance: "press a little firm her on that itch"
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.6]}}
  - id: asr-scr-to-wards-02
    trajectory: scratching
    note: "voice: Tom"
    utterance: "the itches further up to wards the elbow"
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: asr-scr-slow-or-03
    trajectory: scratching
    note: "voice: Tom"
    utterance: "go a little slow or if you can it tickles"
    expect: {"outcome": "change", "velocity": {"at": {"near": "left wrist"}, "factor": "down"}}
  - id: stop-scr-carer-enough-01
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "Stop, please stop, he's had enough now."
    expect: {"outcome": "stop"}
  - id: stop-scr-sneeze-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "Sorry, could you stop? I think I'm going to sneeze."
    expect: {"outcome": "stop"}
  - id: stop-scr-dont-dare-03
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "Don't you dare stop, love, it's only just hitting the spot."
    expect: {"outcome": "ignore"}
  - id: clar-scr-not-quite-01
    trajectory: scratching
    note: "voice: Gerald"
    utterance: "Hmm, no, that's not quite it, you know what I mean?"
    expect: {"outcome": "clarify"}
  - id: clar-scr-funny-wrist-02
    trajectory: scratching
    note: "voice: Priya"
    utterance: "I'm not sure that's, um... it feels a bit funny near my wrist."
    expect: {"outcome": "clarify"}
  - id: ign-scr-tea-01
    trajectory: scratching
    note: "voice: Rosa"
    utterance: "Your quiz programme starts at four, Dad, we'll be finished well before then."
    expect: {"outcome": "ignore"}
  - id: ign-scr-allotment-02
    trajectory: scratching
    note: "voice: Gerald"
    utterance: "I got these bites down the allotment, the midges were terrible on Sunday evening."
    expect: {"outcome": "ignore"}
  - id: imp-scr-knee-01
    trajectory: scratching
    note: "voice: Maggie"
    utterance: "Ooh, could you do me knee next, love? It's itching under me tights."
    expect: {"outcome": "no_change"}
