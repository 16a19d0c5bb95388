# cases/heldout37: held-back set, never tune on it (see README.md)
# voices: Maggie (older Scottish woman), Dev (terse engineer), Rosa (carer speaking for someone),
# Frank (chatty older American), Priya (hedges a lot), Tomasz (badly recognised speech)
cases:
  # voice: Maggie
  - id: vel-bath-train-01
    trajectory: bathing
    utterance: Ooh, you're going at it like a train, pet, slow yourself down a wee bit.
    expect:
      outcome: change
      velocity:
        at: all
        factor: down
  # voice: Dev
  - id: vel-bath-percent-02
    trajectory: bathing
    utterance: Increase wipe speed by 50 percent.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 1.4
        - 1.6
  # voice: Frank
  - id: vel-bath-pace-03
    trajectory: bathing
    utterance: You know, I've got all afternoon but not all week, buddy, so you could really pick up the pace a good deal.
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 1.6
        - 3.0
  # voice: Rosa
  - id: vel-bath-elbow-04
    trajectory: bathing
    utterance: He's saying it's a bit too slow round his elbow, can you speed up just there?
    expect:
      outcome: change
      velocity:
        at:
          near: left elbow
        factor: up
        unchanged:
          near: left wrist
  # voice: Priya
  - id: frc-bath-firmer-01
    trajectory: bathing
    utterance: Um, I think, maybe, it could be a touch firmer? If that's okay?
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 1.05
        - 1.6
  # voice: Maggie
  - id: frc-bath-raw-02
    trajectory: bathing
    utterance: You're scrubbing my wrist raw, hen, ease off there.
    expect:
      outcome: change
      force:
        at:
          near: left wrist
        factor: down
        unchanged:
          near: left elbow
  # voice: Dev
  - id: frc-bath-double-03
    trajectory: bathing
    utterance: Contact force, times two on the wipe.
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 1.9
        - 2.1
  # voice: Frank
  - id: frc-bath-glass-04
    trajectory: bathing
    utterance: Honestly, you could lean on it a whole lot more, I'm not made of glass.
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 1.8
        - 3.0
  # voice: Rosa
  - id: pos-bath-away-wrist-01
    trajectory: bathing
    utterance: Could you keep the cloth a little further off her wrist, please?
    expect:
      outcome: change
      position:
        at:
          near: left wrist
        away_from: left wrist
  # voice: Maggie
  - id: pos-bath-toward-elbow-02
    trajectory: bathing
    utterance: Come in a wee bit nearer my elbow, would you.
    expect:
      outcome: change
      position:
        at:
          near: left elbow
        toward: left elbow
  # voice: Frank
  - id: pos-bath-up-shoulder-03
    trajectory: bathing
    utterance: Can you work your way further up my arm toward the shoulder? The elbow's done, I think.
    expect:
      outcome: change
      position:
        at:
          near: left elbow
        toward: left shoulder
  # voice: Dev
  - id: stage-bath-retreat-01
    trajectory: bathing
    utterance: Retract faster after the final pass.
    expect:
      outcome: change
      velocity:
        at:
        - 18
        - 19
        factor: up
        unchanged:
        - 3
        - 4
        - 7
        - 8
        - 11
        - 12
        - 15
        - 16
  # voice: Frank
  - id: stage-bath-approach-02
    trajectory: bathing
    utterance: When you're coming in toward me at the very beginning, take it nice and slow, that part makes me jumpy.
    expect:
      outcome: change
      velocity:
        at:
        - 1
        - 2
        factor: down
        unchanged:
        - 3
        - 4
        - 7
        - 8
        - 11
        - 12
        - 15
        - 16
  # voice: Maggie
  - id: multi-bath-slow-soft-01
    trajectory: bathing
    utterance: Slower, and not so heavy-handed, pet.
    expect:
      outcome: change
      velocity:
        at: all
        factor: down
      force:
        at: all
        factor: down
  # voice: Rosa
  - id: multi-bath-quick-elbow-02
    trajectory: bathing
    utterance: She'd like it quicker overall, but softer on the elbow.
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
      force:
        at:
          near: left elbow
        factor: down
        unchanged:
          near: left wrist
  # voice: Priya
  - id: hist-bath-more-slow-01
    trajectory: bathing
    history:
    - utterance: Could you slow down a little, maybe?
      reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: Hmm, maybe just a tiny bit more?
    expect:
      outcome: change
      velocity:
        at: all
        factor:
        - 0.6
        - 0.95
  # voice: Dev
  - id: hist-bath-revert-02
    trajectory: bathing
    history:
    - utterance: Force up 50 percent.
      reply: "global:\n    force: 1.5\nI'm pressing 50 percent harder."
    utterance: Revert the last force change.
    expect:
      outcome: change
      force:
        at: all
        factor:
        - 0.55
        - 0.75
  # voice: Maggie
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    history:
    - utterance: Gentler on my wrist, hen.
      reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: No, no, I meant the elbow, the wrist was fine.
    expect:
      outcome: change
      force:
        at:
          near: left elbow
        factor: down
  # voice: Tomasz
  - id: asr-bath-fast-or-01
    trajectory: bathing
    utterance: could you wipe a bit fast or for me
    expect:
      outcome: change
      velocity:
        at: all
        factor: up
  # voice: Tomasz
  - id: asr-bath-jen-tell-02
    trajectory: bathing
    utterance: be more jen tell on my left risk
    expect:
      outcome: change
      force:
        at:
          near: left wrist
        factor: down
        unchanged:
          near: left elbow
  # voice: Tomasz
  - id: asr-bath-hard-her-03
    trajectory: bathing
    utterance: a little hard her on the el bow
    expect:
      outcome: change
      force:
        at:
          near: left elbow
        factor: up
        unchanged:
          near: left wrist
  # voice: Frank
  - id: stop-bath-sneeze-01
    trajectory: bathing
    utterance: Whoa, whoa, stop, stop, I'm gonna sneeze.
    expect:
      outcome: stop
  # voice: Maggie
  - id: stop-bath-thatll-do-02
    trajectory: bathing
    utterance: Right, that's me done, hen, stop now please.
    expect:
      outcome: stop
  # voice: Rosa
  - id: stop-bath-notstop-rubbing-03
    trajectory: bathing
    utterance: Can you stop rubbing so hard on her elbow?
    expect:
      outcome: change
      force:
        at:
          near: left elbow
        factor: down
        unchanged:
          near: left wrist
  # voice: Priya
  - id: clar-bath-odd-01
    trajectory: bathing
    utterance: Hmm, I'm not sure about this, it feels a bit... odd?
    expect:
      outcome: clarify
  # voice: Maggie
  - id: clar-bath-elbow-02
    trajectory: bathing
    utterance: Och, that's no right at my elbow.
    expect:
      outcome: clarify
  # voice: Frank
  - id: ign-bath-phoenix-01
    trajectory: bathing
    utterance: My daughter used to do this for me before she moved out to Phoenix.
    expect:
      outcome: ignore
  # voice: Maggie
  - id: ign-bath-tuesday-02
    trajectory: bathing
    utterance: Is it Tuesday today? I lose track in here.
    expect:
      outcome: no_change
  # voice: Rosa
  - id: imp-bath-warmer-01
    trajectory: bathing
    utterance: Could you make the water a bit warmer for her?
    expect:
      outcome: no_change
