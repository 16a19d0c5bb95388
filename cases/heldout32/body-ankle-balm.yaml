# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
  - id: vel-ank-steadier-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "You're going at a fair old lick, can you take it steadier?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-ank-programme-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Could you speed it up a little? My programme's on in ten minutes."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-ank-half-left-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "Half the speed round my left ankle, please, it's tender."
    expect:
      outcome: change
      velocity: {at: {near: left ankle}, factor: [0.4, 0.62], unchanged: {near: right ankle}}
  - id: vel-ank-right-time-04
    trajectory: scenes/ankle-balm.yaml
    utterance: "Take your time over my right ankle, that's the bad one."
    expect:
      outcome: change
      velocity: {at: {near: right ankle}, factor: down, unchanged: {near: left ankle}}
  - id: vel-ank-snail-05
    trajectory: scenes/ankle-balm.yaml
    utterance: "That's a snail's pace, love, you can go a lot quicker than that."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: frc-ank-soak-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Rub it in a bit firmer, it's not soaking in."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-ank-rough-left-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Ow, that's rough on the left ankle bone."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: frc-ank-feet-lighter-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "Much lighter on the tops of my feet, the skin's thin there."
    expect:
      outcome: change
      force: {at: [11, 12, 24, 25], factor: [0.33, 0.56]}
  - id: frc-ank-twice-right-04
    trajectory: scenes/ankle-balm.yaml
    utterance: "Could you put twice the pressure on my right ankle?"
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: [1.75, 2.1], unchanged: {near: left ankle}}
  - id: frc-ank-heavy-05
    trajectory: scenes/ankle-balm.yaml
    utterance: "Not so heavy-handed, pet."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: pos-ank-wide-left-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "You're rubbing a bit wide of my left ankle bone, get closer in."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left ankle}
  - id: pos-ank-sore-right-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Keep off my right ankle a bit, there's a sore patch."
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: pos-ank-up-left-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "Work further up my left leg, the dry bit's higher."
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left knee}
  - id: pos-ank-down-right-04
    trajectory: scenes/ankle-balm.yaml
    utterance: "A bit lower down on the right one, nearer my foot."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right foot}
  - id: pos-ank-tickles-05
    trajectory: scenes/ankle-balm.yaml
    utterance: "Not so near the top of my left foot, it tickles."
    expect:
      outcome: change
      position: {at: {near: left foot}, away_from: left foot}
  - id: pos-ank-shin-right-06
    trajectory: scenes/ankle-balm.yaml
    utterance: "Move up my right shin a touch."
    expect:
      outcome: change
      position: {at: {near: right ankle}, toward: right knee}
  - id: stage-ank-approach-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Come in nice and slow before you touch me, I jump easily."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10]}
  - id: stage-ank-sharpish-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Once you've finished, you can get out of my way a bit sharpish."
    expect:
      outcome: change
      velocity: {at: [26, 27], factor: up, unchanged: [16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: stage-ank-start-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "You can come over a bit quicker at the start, I'm not nervous."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [1.05, 1.6], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-ank-slow-soft-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Slower and softer, please, my skin's ever so dry."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-ank-quick-right-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Quicker overall, but don't press as hard on my right ankle."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: right ankle}, factor: down, unchanged: {near: left ankle}}
  - id: multi-ank-left-firm-close-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "A little firmer on the left ankle, and a little closer in as well."
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: [1.05, 1.6], unchanged: {near: right ankle}}
      position: {at: {near: left ankle}, toward: left ankle}
  - id: hist-ank-more-slow-01
    trajectory: scenes/ankle-balm.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "A smidge more."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-ank-meant-right-02
    trajectory: scenes/ankle-balm.yaml
    history:
      - utterance: "Press harder on my left ankle."
        reply: "left ankle:\n    force: 2.0\nI'm pressing harder on your left ankle."
    utterance: "Ah, sorry, wrong foot, it's the right ankle I meant."
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: up}
  - id: hist-ank-other-way-03
    trajectory: scenes/ankle-balm.yaml
    history:
      - utterance: "Move closer to my right ankle."
        reply: "right ankle:\n    attract: 2.0\nI'm moving closer to your right ankle."
    utterance: "Other way, actually, that's too close."
    expect:
      outcome: change
      position: {at: {near: right ankle}, away_from: right ankle}
  - id: hist-ank-answer-04
    trajectory: scenes/ankle-balm.yaml
    history:
      - utterance: "That's not right, that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're rubbing too hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-ank-scrap-05
    trajectory: scenes/ankle-balm.yaml
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Scrap that, it was nicer at the old speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: asr-ank-write-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "bit more gentle on the write ankle please"
    expect:
      outcome: change
      force: {at: {near: right ankle}, factor: [0.6, 0.95], unchanged: {near: left ankle}}
  - id: asr-ank-fastor-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "you could go fast or if you like"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-ank-andcall-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "press harder on my left and call"
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: up, unchanged: {near: right ankle}}
  - id: asr-ank-uncle-04
    trajectory: scenes/ankle-balm.yaml
    utterance: "a bit closer to my left uncle"
    expect:
      outcome: change
      position: {at: {near: left ankle}, toward: left ankle}
  - id: asr-ank-weight-05
    trajectory: scenes/ankle-balm.yaml
    utterance: "you can speed up on the weight back"
    expect:
      outcome: change
      velocity: {at: [26, 27], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25]}
  - id: stop-ank-stinging-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Stop, stop, it's stinging!"
    expect:
      outcome: stop
  - id: stop-ank-plenty-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "That's plenty now, please stop."
    expect:
      outcome: stop
  - id: stop-ank-cramp-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "Oh, could you stop a moment? My foot's cramping."
    expect:
      outcome: stop
  - id: stop-ank-digging-04
    trajectory: scenes/ankle-balm.yaml
    utterance: "Can you stop digging in on my left ankle bone?"
    expect:
      outcome: change
      force: {at: {near: left ankle}, factor: down, unchanged: {near: right ankle}}
  - id: clar-ank-dunno-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Hmm, I don't know about this."
    expect:
      outcome: clarify
  - id: clar-ank-peculiar-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "That feels a bit peculiar on my left ankle."
    expect:
      outcome: clarify
  - id: clar-ank-notlike-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "Ooh. No. Not like that."
    expect:
      outcome: clarify
  - id: ign-ank-phone-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Sorry, that was me talking to our Janet on the phone."
    expect:
      outcome: ignore
  - id: ign-ank-eucalyptus-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "That balm smells of eucalyptus, doesn't it?"
    expect:
      outcome: ignore
  - id: ign-ank-dance-03
    trajectory: scenes/ankle-balm.yaml
    utterance: "I used to go dancing every Saturday night, you know."
    expect:
      outcome: ignore
  - id: imp-ank-hands-01
    trajectory: scenes/ankle-balm.yaml
    utterance: "Could you do my hands as well after?"
    expect:
      outcome: no_change
  - id: imp-ank-warm-02
    trajectory: scenes/ankle-balm.yaml
    utterance: "Could you warm that balm up a bit first? It's like ice."
    expect:
      outcome: no_change
