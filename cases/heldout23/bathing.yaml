# cases/heldout23: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-tooquick-01
    trajectory: bathing
    utterance: Too quick for me, dear.
    expect:
      outcome: change
      velocity: {at: all, factor: down}
    note: frail
  - id: vel-bath-weebit-02
    trajectory: bathing
    utterance: You know, I used to scrub the boat deck every Sunday and I never once rushed it like this, so if you could just take it a wee bit easier on the speed, that'd be grand.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [0.6, 0.95]
    note: chatty
  - id: vel-bath-elbowthird-03
    trajectory: bathing
    utterance: Drop the velocity around the elbow by about a third.
    expect:
      outcome: change
      velocity:
        at: {near: left elbow}
        factor: [0.6, 0.75]
        unchanged: {near: left wrist}
    note: technical
  - id: frc-bath-double-01
    trajectory: bathing
    utterance: Increase the contact force to roughly double what it is now.
    expect:
      outcome: change
      force:
        at: all
        factor: [1.8, 2.2]
    note: technical
  - id: frc-bath-tender-02
    trajectory: bathing
    utterance: Ease off on her wrist, it's a bit tender there today.
    expect:
      outcome: change
      force:
        at: {near: left wrist}
        factor: down
        unchanged: {near: left elbow}
    note: carer
  - id: frc-bath-elbowgrease-03
    trajectory: bathing
    utterance: Oh, you can give it a proper scrub, love, put some elbow grease into it, I'm not made of glass.
    expect:
      outcome: change
      force: {at: all, factor: up}
    note: chatty; idiom, not the elbow
  - id: pos-bath-abovelbow-01
    trajectory: bathing
    utterance: Could you go a bit further up, past the elbow? That top part of the arm never gets done properly.
    expect:
      outcome: change
      position:
        at: {near: left elbow}
        toward: left shoulder
    note: chatty
  - id: pos-bath-keepoff-02
    trajectory: bathing
    utterance: Mind my elbow. Keep off it a bit.
    expect:
      outcome: change
      position:
        at: {near: left elbow}
        away_from: left elbow
    note: frail
  - id: stage-bath-headingoff-01
    trajectory: bathing
    utterance: Once you're done and heading off, you can move quicker.
    expect:
      outcome: change
      velocity:
        at: [18, 19]
        factor: up
        unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
    note: carer
  - id: stage-bath-comingin-02
    trajectory: bathing
    utterance: Slow coming in, please. It startles me.
    expect:
      outcome: change
      velocity:
        at: [1, 2]
        factor: down
        unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
    note: frail
  - id: stage-bath-transit-03
    trajectory: bathing
    utterance: The repositioning moves between strokes are sluggish, speed those up and leave the strokes themselves alone.
    expect:
      outcome: change
      velocity:
        at: [5, 6, 9, 10, 13, 14]
        factor: up
        unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
    note: technical
  - id: multi-bath-slowsoft-01
    trajectory: bathing
    utterance: Slower, and not so hard.
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
    note: frail
  - id: multi-bath-firmelbow-02
    trajectory: bathing
    utterance: Firmer at the elbow, and slow down a touch overall.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [0.6, 0.95]
      force:
        at: {near: left elbow}
        factor: up
        unchanged: {near: left wrist}
    note: technical
  - id: multi-bath-outgentle-03
    trajectory: bathing
    utterance: Bit quicker on the way out at the end, and go gentler on her elbow.
    expect:
      outcome: change
      velocity:
        at: [18, 19]
        factor: up
        unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
      force:
        at: {near: left elbow}
        factor: down
        unchanged: {near: left wrist}
    note: carer
  - id: hist-bath-littlemore-01
    trajectory: bathing
    history:
    - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a little harder."}
    utterance: Mm. Little more.
    expect:
      outcome: change
      force:
        at: all
        factor: [1.05, 1.8]
    note: frail; follow-up
  - id: hist-bath-putback-02
    trajectory: bathing
    history:
    - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
    utterance: Ooh no, that's far too brisk for an old codger like me, put it back the way it was, would you.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [0.45, 0.56]
    note: chatty; undo
  - id: hist-bath-meantelbow-03
    trajectory: bathing
    history:
    - {utterance: Gentler on my wrist., reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."}
    utterance: 'Correction: I meant the elbow, not the wrist.'
    expect:
      outcome: change
      force:
        at: {near: left elbow}
        factor: down
    note: technical; re-target
  - id: hist-bath-roughthere-04
    trajectory: bathing
    history:
    - {utterance: It's not right on my elbow., reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"}
    utterance: She says it's too rough there.
    expect:
      outcome: change
      force:
        at: {near: left elbow}
        factor: down
        unchanged: {near: left wrist}
    note: carer; answer to a question
  - id: asr-bath-rest-01
    trajectory: bathing
    utterance: gentler around my rest please
    expect:
      outcome: change
      force:
        at: {near: left wrist}
        factor: down
        unchanged: {near: left elbow}
    note: 'asr: rest = wrist'
  - id: asr-bath-quickher-02
    trajectory: bathing
    utterance: could you go a little quick her
    expect:
      outcome: change
      velocity:
        at: all
        factor: [1.05, 1.6]
    note: 'asr: quick her = quicker'
  - id: asr-bath-hardor-03
    trajectory: bathing
    utterance: um press hard or at the elbow
    expect:
      outcome: change
      force:
        at: {near: left elbow}
        factor: up
        unchanged: {near: left wrist}
    note: 'asr: hard or = harder'
  - id: stop-bath-stopstop-01
    trajectory: bathing
    utterance: Stop. Stop.
    expect: {outcome: stop}
    note: frail
  - id: stop-bath-sneeze-02
    trajectory: bathing
    utterance: Hang on, hang on, stop a minute, I need to sneeze.
    expect: {outcome: stop}
    note: chatty
  - id: stop-bath-heavyhanded-03
    trajectory: bathing
    utterance: Stop being so heavy-handed with her.
    expect:
      outcome: change
      force: {at: all, factor: down}
    note: carer; not a stop
  - id: clar-bath-carefor-01
    trajectory: bathing
    utterance: Ooh, I don't care for that.
    expect: {outcome: clarify}
    note: frail
  - id: clar-bath-offelbow-02
    trajectory: bathing
    utterance: Something's off at the elbow.
    expect: {outcome: clarify}
    note: technical
  - id: ign-bath-hairyarms-01
    trajectory: bathing
    utterance: My late wife used to say I had the hairiest arms in all of Lancashire, you know.
    expect: {outcome: ignore}
    note: chatty
  - id: ign-bath-kettle-02
    trajectory: bathing
    utterance: I'll pop the kettle on after this, Margaret.
    expect: {outcome: ignore}
    note: carer
  - id: imp-bath-feet-01
    trajectory: bathing
    utterance: Do my feet after.
    expect: {outcome: no_change}
    note: frail
