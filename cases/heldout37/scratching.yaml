# cases/heldout37: held-back set, never tune on it (see README.md)
# voices: Maggie (older Scottish woman), Dev (terse engineer), Rosa (carer speaking for someone),
# Frank (chatty older American), Priya (hedges a lot), Tomasz (badly recognised speech)
cases:
  # voice: Dev
  - id: vel-scr-percent-01
    trajectory: scratching
    utterance: Scratch speed down 30 percent.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.65
        - 0.75
  # voice: Maggie
  - id: vel-scr-awful-slow-02
    trajectory: scratching
    utterance: Quicken up a wee bit, would you, it's awful slow.
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
  # voice: Priya
  - id: vel-scr-ever-so-03
    trajectory: scratching
    utterance: I don't want to be a bother, but maybe it could go ever so slightly quicker?
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 1.05
        - 1.6
  # voice: Frank
  - id: vel-scr-hummingbird-04
    trajectory: scratching
    utterance: Gosh, you're zipping back and forth like a hummingbird, slow it way down, friend.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.33
        - 0.56
  # voice: Rosa
  - id: frc-scr-barely-01
    trajectory: scratching
    utterance: He can barely feel it, can you scratch harder?
    expect:
      outcome: change
      force:
        at: all
        factor: up
  # voice: Dev
  - id: frc-scr-half-02
    trajectory: scratching
    utterance: Reduce force to half.
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 0.45
        - 0.55
  # voice: Maggie
  - id: frc-scr-skin-off-03
    trajectory: scratching
    utterance: Not so hard, pet, you'll have the skin off me.
    expect:
      outcome: change
      force:
        at: all
        factor: down
  # voice: Frank
  - id: frc-scr-dig-in-04
    trajectory: scratching
    utterance: You could dig in a little more, it's barely touching the itch.
    expect:
      outcome: change
      force:
        at: all
        factor: up
  # voice: Frank
  - id: pos-scr-up-elbow-01
    trajectory: scratching
    utterance: Could you scoot further up my arm? The itch is more up toward the elbow.
    expect:
      outcome: change
      position:
        at:
          near: left wrist
        toward: left elbow
  # voice: Priya
  - id: pos-scr-closer-wrist-02
    trajectory: scratching
    utterance: Um, maybe a little lower? Like, closer to my wrist, sorry?
    expect:
      outcome: change
      position:
        at:
          near: left wrist
        toward: left wrist
  # voice: Rosa
  - id: pos-scr-off-wrist-03
    trajectory: scratching
    utterance: She says don't go so close to her wrist bone, keep off it a bit.
    expect:
      outcome: change
      position:
        at:
          near: left wrist
        away_from: left wrist
  # voice: Priya
  - id: stage-scr-retreat-01
    trajectory: scratching
    utterance: Could you maybe move away a bit quicker once you've finished scratching?
    expect:
      outcome: change
      velocity:
        at:
        - 13
        - 14
        factor: up
        unchanged:
        - 4
        - 5
        - 6
        - 7
        - 8
        - 9
        - 10
        - 11
  # voice: Maggie
  - id: stage-scr-approach-02
    trajectory: scratching
    utterance: When you first come at me, come slower, it gives me a fright.
    expect:
      outcome: change
      velocity:
        at:
        - 1
        - 2
        factor: down
        unchanged:
        - 4
        - 5
        - 6
        - 7
        - 8
        - 9
        - 10
        - 11
  # voice: Dev
  - id: multi-scr-faster-firmer-01
    trajectory: scratching
    utterance: Scratch rate and pressure both up.
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
      force:
        at: all
        factor: up
  # voice: Frank
  - id: multi-scr-tad-slower-up-02
    trajectory: scratching
    utterance: Go a tad slower, and maybe a smidge up the arm, closer to the elbow would be great.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.6
        - 0.95
      position:
        at:
          near: left wrist
        toward: left elbow
  # voice: Rosa
  - id: hist-scr-softer-01
    trajectory: scratching
    history:
    - utterance: Can you go a bit gentler for him?
      reply: "global:\n    force: 1/1.5\nI'll be a bit gentler."
    utterance: He says even softer than that.
    expect:
      outcome: change
      force:
        at: all
        factor: down
  # voice: Frank
  - id: hist-scr-too-much-02
    trajectory: scratching
    history:
    - utterance: Speed it up, would ya?
      reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: Eh, that's too much, put it back how it was.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.45
        - 0.6
  # voice: Maggie
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
    - utterance: Och, I don't like that.
      reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: It's scratching too hard, that's what.
    expect:
      outcome: change
      force:
        at: all
        factor: down
  # voice: Tomasz
  - id: asr-scr-hard-are-01
    trajectory: scratching
    utterance: scratch a bit hard are
    expect:
      outcome: change
      force:
        at: all
        factor: up
  # voice: Tomasz
  - id: asr-scr-slow-were-02
    trajectory: scratching
    utterance: can you go slow were on this
    expect:
      outcome: change
      velocity:
        at: all
        factor: down
  # voice: Tomasz
  - id: asr-scr-to-word-03
    trajectory: scratching
    utterance: more up to word my elbow
    expect:
      outcome: change
      position:
        at:
          near: left wrist
        toward: left elbow
  # voice: Dev
  - id: stop-scr-motion-01
    trajectory: scratching
    utterance: Stop the motion now.
    expect:
      outcome: stop
  # voice: Priya
  - id: stop-scr-sorry-02
    trajectory: scratching
    utterance: Oh, um, sorry, could you stop? Please stop.
    expect:
      outcome: stop
  # voice: Frank
  - id: stop-scr-notstop-spot-03
    trajectory: scratching
    utterance: Don't stop, that's the spot, just keep going right there.
    expect:
      outcome: no_change
  # voice: Frank
  - id: clar-scr-nah-01
    trajectory: scratching
    utterance: Nah, something's off with that, buddy.
    expect:
      outcome: clarify
  # voice: Rosa
  - id: clar-scr-face-02
    trajectory: scratching
    utterance: She's pulling a face, I don't think she likes it.
    expect:
      outcome: clarify
  # voice: Dev
  - id: ign-scr-battery-01
    trajectory: scratching
    utterance: Remind me to check the battery log after this session.
    expect:
      outcome: no_change
  # voice: Maggie
  - id: ign-scr-sun-02
    trajectory: scratching
    utterance: Lovely day out there, the sun's splitting the trees.
    expect:
      outcome: ignore
  # voice: Priya
  - id: imp-scr-back-01
    trajectory: scratching
    utterance: Could you maybe do my back instead? It's itchy right in the middle.
    expect:
      outcome: no_change
