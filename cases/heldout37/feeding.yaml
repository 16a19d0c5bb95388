# cases/heldout37: held-back set, never tune on it (see README.md)
# voices: Maggie (older Scottish woman), Dev (terse engineer), Rosa (carer speaking for someone),
# Frank (chatty older American), Priya (hedges a lot), Tomasz (badly recognised speech)
cases:
  # voice: Maggie
  - id: vel-feed-awful-slow-01
    trajectory: feeding
    utterance: Ach, you're awful slow at this, speed it up a wee bit.
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
  # voice: Dev
  - id: vel-feed-times-three-02
    trajectory: feeding
    utterance: Velocity times three.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 2.8
        - 3.0
  # voice: Priya
  - id: vel-feed-generally-03
    trajectory: feeding
    utterance: Is it possible to go, um, a little bit slower? Just generally?
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.6
        - 0.95
  # voice: Rosa
  - id: vel-feed-mouth-04
    trajectory: feeding
    utterance: Slow down near his mouth, he needs time to take the food off.
    expect:
      outcome: change
      velocity:
        at:
          near: mouth
        factor: down
        unchanged:
          near: bowl
  # voice: Frank
  - id: frc-feed-lips-01
    trajectory: feeding
    utterance: You're jabbing that spoon at my lips a bit hard there.
    expect:
      outcome: change
      force:
        at:
          near: mouth
        factor: down
        unchanged:
          near: bowl
  # voice: Dev
  - id: frc-feed-third-02
    trajectory: feeding
    utterance: Decrease scoop force in the bowl by a third.
    expect:
      outcome: change
      force:
        at:
          near: bowl
        factor:
        - 0.6
        - 0.78
        unchanged:
          near: mouth
  # voice: Maggie
  - id: frc-feed-scrape-03
    trajectory: feeding
    utterance: Press down in the bowl a bit harder, you're only getting a scrape.
    expect:
      outcome: change
      force:
        at:
          near: bowl
        factor: up
        unchanged:
          near: mouth
  # voice: Priya
  - id: frc-feed-all-round-04
    trajectory: feeding
    utterance: Maybe a touch less pressure all round? If that makes sense?
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 0.6
        - 0.95
  # voice: Frank
  - id: pos-feed-closer-mouth-01
    trajectory: feeding
    utterance: Bring the spoon in closer to my mouth, I'm having to lean way forward.
    expect:
      outcome: change
      position:
        at:
          near: mouth
        toward: mouth
  # voice: Priya
  - id: pos-feed-further-back-02
    trajectory: feeding
    utterance: Could it maybe stop a little further back from my mouth? Sorry.
    expect:
      outcome: change
      position:
        at:
          near: mouth
        away_from: mouth
  # voice: Dev
  - id: pos-feed-standoff-03
    trajectory: feeding
    utterance: 'Mouth approach: increase standoff distance slightly.'
    expect:
      outcome: change
      position:
        at:
          near: mouth
        away_from: mouth
  # voice: Rosa
  - id: stage-feed-back-bowl-01
    trajectory: feeding
    utterance: She'd like it a bit quicker when it's going back to the bowl.
    expect:
      outcome: change
      velocity:
        at:
        - 8
        - 15
        - 22
        factor: up
        unchanged:
        - 6
        - 7
        - 13
        - 14
        - 20
        - 21
  # voice: Frank
  - id: stage-feed-up-mouth-02
    trajectory: feeding
    utterance: When you're bringing the spoon up to my mouth, go easy, slower, I don't want it all down my shirt.
    expect:
      outcome: change
      velocity:
        at:
        - 6
        - 13
        - 20
        factor: down
        unchanged:
        - 3
        - 4
        - 10
        - 11
        - 17
        - 18
  # voice: Maggie
  - id: multi-feed-spoon-mouth-01
    trajectory: feeding
    utterance: Slower wi' the spoon, and gentler at my mouth, hen.
    expect:
      outcome: change
      velocity:
        at: all
        factor: down
      force:
        at:
          near: mouth
        factor: down
        unchanged:
          near: bowl
  # voice: Dev
  - id: multi-feed-twenty-02
    trajectory: feeding
    utterance: Increase speed 20 percent and reduce force 20 percent.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 1.15
        - 1.25
      force:
        at: all
        factor:
        - 0.75
        - 0.85
  # voice: Frank
  - id: hist-feed-little-more-01
    trajectory: feeding
    history:
    - utterance: Bring the spoon closer to my mouth, would ya?
      reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: Little bit more than that, pal.
    expect:
      outcome: change
      position:
        at:
          near: mouth
        toward: mouth
  # voice: Priya
  - id: hist-feed-undo-02
    trajectory: feeding
    history:
    - utterance: Could you perhaps slow down a little?
      reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: Actually, sorry, could you undo that? It was better before.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 1.4
        - 1.6
  # voice: Rosa
  - id: hist-feed-answer-03
    trajectory: feeding
    history:
    - utterance: He's not happy with that.
      reply: "global:\n    clarification: true\nWhat would he like me to change?"
    utterance: He says it's going too fast for him.
    expect:
      outcome: change
      velocity:
        at: all
        factor: down
  # voice: Tomasz
  - id: asr-feed-mouse-01
    trajectory: feeding
    utterance: bring it near her to my mouse
    expect:
      outcome: change
      position:
        at:
          near: mouth
        toward: mouth
  # voice: Tomasz
  - id: asr-feed-slow-her-02
    trajectory: feeding
    utterance: slow her near the bowl
    expect:
      outcome: change
      velocity:
        at:
          near: bowl
        factor: down
        unchanged:
          near: mouth
  # voice: Tomasz
  - id: asr-feed-quick-her-03
    trajectory: feeding
    utterance: go a bit quick her
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
  # voice: Rosa
  - id: stop-feed-coughing-01
    trajectory: feeding
    utterance: Stop, please, she's coughing.
    expect:
      outcome: stop
  # voice: Frank
  - id: stop-feed-hold-it-02
    trajectory: feeding
    utterance: Hey, hey, hold it, stop!
    expect:
      outcome: stop
  # voice: Maggie
  - id: stop-feed-notstop-rushing-03
    trajectory: feeding
    utterance: Stop rushing me, hen, I've no finished chewing yet.
    expect:
      outcome: change
      velocity:
        at:
          near: mouth
        factor: down
  # voice: Priya
  - id: clar-feed-not-working-01
    trajectory: feeding
    utterance: Hmm, I don't know, something about that isn't quite working for me?
    expect:
      outcome: clarify
  # voice: Frank
  - id: clar-feed-weird-mouth-02
    trajectory: feeding
    utterance: Ehh, that's kinda weird near my mouth.
    expect:
      outcome: clarify
  # voice: Rosa
  - id: ign-feed-applesauce-01
    trajectory: feeding
    utterance: He always has his applesauce at lunch, don't you, love?
    expect:
      outcome: ignore
  # voice: Dev
  - id: ign-feed-prototype-02
    trajectory: feeding
    utterance: This prototype's holding up well, actually.
    expect:
      outcome: no_change
  # voice: Maggie
  - id: imp-feed-sugar-01
    trajectory: feeding
    utterance: Could ye put a wee drop of sugar in that?
    expect:
      outcome: no_change
