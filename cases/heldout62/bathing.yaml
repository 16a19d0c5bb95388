# cases/heldout62: held-back set, never tune on it (see README.md)
# Part A, built-in scenario bathing. Voices: Morag, Dev, Linda, Bernie, Priya, Ray (see note: on each case).
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: voice Morag
    utterance: "Och, ye're rushing me, hen. Take it a wee bit slower."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-faster-02
    trajectory: bathing
    note: voice Bernie
    utterance: "You know, at this rate we'll be here till Christmas. Could you pick up the pace a whole lot?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-bath-elbow-03
    trajectory: bathing
    note: voice Priya
    utterance: "Um, sorry, would it be possible to go maybe just a touch slower around my elbow? If that's okay."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.55, 0.97], unchanged: {near: left wrist}}
  - id: frc-bath-gentle-01
    trajectory: bathing
    note: voice Linda
    utterance: "Mum's skin is ever so thin, so please go much gentler with the cloth."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-bath-number-02
    trajectory: bathing
    note: voice Dev
    utterance: "Add fifty percent to the wiping force."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: frc-bath-wrist-03
    trajectory: bathing
    note: voice Morag
    utterance: "Ye can scrub a wee bit harder at my wrist, it's no' getting clean."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.03, 1.7], unchanged: {near: left elbow}}
  - id: pos-bath-awaywrist-01
    trajectory: bathing
    note: voice Priya
    utterance: "I think, um, maybe the cloth could stay a little further away from my wrist? If that makes sense."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-towardelbow-02
    trajectory: bathing
    note: voice Bernie
    utterance: "Could you get right into the crook of my elbow? You keep missing the bit on the inside there."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-upchain-03
    trajectory: bathing
    note: voice Linda
    utterance: "She'd like you to carry on further up towards her shoulder, not just stop at the elbow."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-downchain-04
    trajectory: bathing
    note: voice Dev
    utterance: "Shift the wipe lower down the arm, toward the wrist end."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-retreat-01
    trajectory: bathing
    note: voice Dev
    utterance: "Faster on the final retract, please."
    expect:
      outcome: change
      velocity: {at: [18], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-approach-02
    trajectory: bathing
    note: voice Morag
    utterance: "When ye come in at the start, come in slower, it gives me a right fright."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-slowfirm-01
    trajectory: bathing
    note: voice Bernie
    utterance: "Slow down a tad and push a little harder, I like a good firm scrub."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-bath-scopes-02
    trajectory: bathing
    note: voice Priya
    utterance: "Could you maybe go a bit quicker overall but, um, softer on the elbow?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    note: voice Morag
    history:
      - utterance: "Go a bit gentler."
        reply: "global:\n    force: 1/1.5\nI'm pressing a bit more gently."
    utterance: "Aye, a wee bit more than that."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: voice Linda
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Oh no, that's too quick for her, put it back the way it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
  - id: hist-bath-meant-03
    trajectory: bathing
    note: voice Bernie
    history:
      - utterance: "Be gentler on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Ah jeez, no, sorry, I meant the elbow. My wrist's fine."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-answer-04
    trajectory: bathing
    note: voice Priya
    history:
      - utterance: "That feels funny round my elbow."
        reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
    utterance: "Um, I guess just... slower there? If that's alright."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: asr-bath-faster-01
    trajectory: bathing
    note: voice Ray
    utterance: "go little fast or"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-bath-gentle-02
    trajectory: bathing
    note: voice Ray
    utterance: "gentle her on the rest please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-harder-03
    trajectory: bathing
    note: voice Ray
    utterance: "more presser on the el bow part"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-explicit-01
    trajectory: bathing
    note: voice Linda
    utterance: "Stop, please, she needs a minute."
    expect:
      outcome: stop
  - id: stop-bath-explicit-02
    trajectory: bathing
    note: voice Bernie
    utterance: "Whoa whoa whoa, stop, the phone's ringing."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    note: voice Morag
    utterance: "Stop scrubbing at me like that, it's far too rough."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.6]}
  - id: clar-bath-vague-01
    trajectory: bathing
    note: voice Priya
    utterance: "Hmm, I'm not sure about this, it just feels a bit... off?"
    expect:
      outcome: clarify
  - id: clar-bath-vague-02
    trajectory: bathing
    note: voice Dev
    utterance: "Not right. Something's off with that pass."
    expect:
      outcome: clarify
  - id: ign-bath-smalltalk-01
    trajectory: bathing
    note: voice Morag
    utterance: "My daughter's bringing the wee ones round after lunch."
    expect:
      outcome: ignore
  - id: ign-bath-smalltalk-02
    trajectory: bathing
    note: voice Bernie
    utterance: "You know, I used to fix radios for a living, back in the day."
    expect:
      outcome: ignore
  - id: imp-bath-feet-01
    trajectory: bathing
    note: voice Linda
    utterance: "While you've got the cloth, could you give her feet a wash too?"
    expect:
      outcome: no_change
