# cases/heldout41: held-back set, never tune on it (see README.md)
# Scene: scenes/jaw-swelling-drainage.yaml (no frame). Approach 1-2, contact passes 3-7, 10-14,
# 17-21 (chin 3/10/17, right jaw 4/11/18, right ear 5/12/19, neck 6/13/20, right collarbone
# 7/14/21), lifts 8-9 and 15-16 between passes, retreat 22-24.
cases:
  # --- velocity ---------------------------------------------------------------------------
  - id: vel-jaw-slowlydoesit-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Slowly does it, my face is still really puffy."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-jaw-littlequicker-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "You could go a little quicker than that, honestly."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-jaw-taketimeear-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Take your time when you get up by my ear."
    expect:
      outcome: change
      velocity: {at: {near: right ear}, factor: down, unchanged: {near: right collarbone}}
  - id: vel-jaw-snailspace-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "It's going at a snail's pace, you can speed it up loads."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-jaw-twicethespeed-05
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Twice the speed would be fine by me."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  # --- force ------------------------------------------------------------------------------
  - id: frc-jaw-barelyfeel-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "I can barely feel that, you can press in more."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-jaw-touchlighter-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Just a touch lighter on the strokes, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-jaw-chin-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Not so much pressure by my chin, that's where it's most swollen."
    expect:
      outcome: change
      force: {at: {near: chin}, factor: down, unchanged: {near: right collarbone}}
  - id: frc-jaw-collarbone-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "You can push a bit harder down at the collarbone end."
    expect:
      outcome: change
      force: {at: {near: right collarbone}, factor: [1.05, 1.6], unchanged: {near: right ear}}
  - id: frc-jaw-milestoohard-05
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Ow, that's miles too hard for a swollen face."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  # --- position ---------------------------------------------------------------------------
  - id: pos-jaw-awayear-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Keep a bit further away from my ear, it tickles."
    expect:
      outcome: change
      position: {at: {near: right ear}, away_from: right ear}
  - id: pos-jaw-closerchin-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Start closer in to my chin."
    expect:
      outcome: change
      position: {at: {near: chin}, toward: chin}
  - id: pos-jaw-downneck-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Go further down my neck with it."
    expect:
      outcome: change
      position: {at: {near: neck}, direction: down}
  - id: pos-jaw-uptocheek-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Bit higher up, more onto my cheekbone."
    expect:
      outcome: change
      position: {at: {near: right jaw}, toward: right cheek}
  - id: pos-jaw-awaymouth-05
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Don't come so near my mouth, it's sore inside."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, away_from: mouth}
  - id: pos-jaw-cornerjaw-06
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Work nearer the corner of my jaw, that's where the lump is."
    expect:
      outcome: change
      position: {at: {near: chin}, toward: right jaw}
  # --- stage ------------------------------------------------------------------------------
  - id: stage-jaw-comeinslow-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Come in nice and slow at the start, I flinch when things come at my face."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down,
                 unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21]}
  - id: stage-jaw-quickeraway-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "You can be a bit quicker moving away once you're done."
    expect:
      outcome: change
      velocity: {at: [23, 24], factor: [1.05, 1.6],
                 unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21]}
  - id: stage-jaw-backoffslow-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Back off slower when you finish, don't whip away from my face like that."
    expect:
      outcome: change
      velocity: {at: [23, 24], factor: down,
                 unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21]}
  # --- multi ------------------------------------------------------------------------------
  - id: multi-jaw-slowerlighter-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Slower and lighter, it's throbbing today."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-jaw-earsoft-faster-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Softer in front of my ear, and generally you can speed up a bit."
    expect:
      outcome: change
      force: {at: {near: right ear}, factor: down, unchanged: {near: right collarbone}}
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: multi-jaw-earawayslow-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Keep away from the ear and go slower round there."
    expect:
      outcome: change
      position: {at: {near: right ear}, away_from: right ear}
      velocity: {at: {near: right ear}, factor: down, unchanged: {near: right collarbone}}
  - id: multi-jaw-harderdown-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Press a little harder and take it further down towards the collarbone."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: neck}, toward: right collarbone}
  # --- history ----------------------------------------------------------------------------
  - id: hist-jaw-stilltoomuch-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    history:
      - utterance: "Gentler, please."
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "Still too much, go lighter again."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-jaw-toofastnow-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    history:
      - utterance: "Speed up."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Oh, that's too fast now, go back to how it was."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-jaw-answer-ear-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    history:
      - utterance: "My ear doesn't feel right."
        reply: "global:\n    clarification: true\nWhat would you like me to change near your ear?"
    utterance: "You're a bit rough round there."
    expect:
      outcome: change
      force: {at: {near: right ear}, factor: down, unchanged: {near: right collarbone}}
  - id: hist-jaw-bitmore-away-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    history:
      - utterance: "Move away from my ear."
        reply: "right ear:\n    attract: 1/2.0\nI'm keeping further from your ear."
    utterance: "Bit further again, if you don't mind."
    expect:
      outcome: change
      position: {at: [5, 12, 19], away_from: right ear}
  - id: hist-jaw-forgetneck-05
    trajectory: scenes/jaw-swelling-drainage.yaml
    history:
      - utterance: "Go slower down my neck."
        reply: "neck:\n    velocity: 1/2.0\nI'm slowing down along your neck."
    utterance: "Actually no, scrap that, the neck was fine as it was."
    expect:
      outcome: change
      velocity: {at: {near: neck}, factor: up, unchanged: [1, 24]}
  # --- speech recognition -----------------------------------------------------------------
  - id: asr-jaw-farmer-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "a bit farmer please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-jaw-year-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "go slow around my year"
    expect:
      outcome: change
      velocity: {at: {near: right ear}, factor: down, unchanged: {near: right collarbone}}
  - id: asr-jaw-callabone-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "press softer on my call a bone"
    expect:
      outcome: change
      force: {at: {near: right collarbone}, factor: down, unchanged: {near: right ear}}
  - id: asr-jaw-weightto-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "weight to hard on the chin"
    expect:
      outcome: change
      force: {at: {near: chin}, factor: [0.33, 0.56], unchanged: {near: right collarbone}}
  # --- stop -------------------------------------------------------------------------------
  - id: stop-jaw-spit-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Stop, please, I need to spit."
    expect:
      outcome: stop
  - id: stop-jaw-nose-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Can you just stop for a sec, my nose is running."
    expect:
      outcome: stop
  - id: stop-jaw-ithurts-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "stop it hurts"
    expect:
      outcome: stop
  - id: stop-jaw-notastop-04
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Stop at my neck, there's no need to go any further down."
    expect:
      outcome: change
      position: {at: {near: right collarbone}, away_from: right collarbone}
  # --- clarify ----------------------------------------------------------------------------
  - id: clar-jaw-weird-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Ugh, that's weird."
    expect:
      outcome: clarify
  - id: clar-jaw-underear-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Something's not right just under my ear."
    expect:
      outcome: clarify
  - id: clar-jaw-notsure-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "I'm not sure about this, it feels a bit off."
    expect:
      outcome: clarify
  # --- ignore -----------------------------------------------------------------------------
  - id: ign-jaw-friday-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "The dentist reckons the swelling should be down by Friday."
    expect:
      outcome: ignore
  - id: ign-jaw-relaxing-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Mm, that's quite relaxing actually."
    expect:
      outcome: ignore
  - id: ign-jaw-radio-03
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Can someone turn that radio off in the corridor?"
    expect:
      outcome: ignore
  # --- impossible -------------------------------------------------------------------------
  - id: imp-jaw-arnica-01
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Put some of the arnica cream on while you're there."
    expect:
      outcome: no_change
  - id: imp-jaw-forehead-02
    trajectory: scenes/jaw-swelling-drainage.yaml
    utterance: "Can you massage my forehead instead?"
    expect:
      outcome: no_change
