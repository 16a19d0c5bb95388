# cases/heldout23: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-rate-01
    trajectory: scratching
    utterance: Scratch faster, the current rate isn't doing anything for the itch.
    expect:
      outcome: change
      velocity:
        at: {near: left wrist}
        factor: up
    note: technical
  - id: vel-scr-rightdown-02
    trajectory: scratching
    utterance: Slow it right down for him, he's jumpy today.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [0.3, 0.6]
    note: carer
  - id: frc-scr-cantfeel-01
    trajectory: scratching
    utterance: Harder. Can't feel it.
    expect:
      outcome: change
      force: {at: all, factor: up}
    note: frail
  - id: frc-scr-bamboo-02
    trajectory: scratching
    utterance: Go on, give it a good old scratch like you mean it, my brother used to do it for me with a bamboo back scratcher and he never held back.
    expect:
      outcome: change
      force: {at: all, factor: up}
    note: chatty
  - id: frc-scr-25pct-03
    trajectory: scratching
    utterance: Reduce the scratching force by 25 percent.
    expect:
      outcome: change
      force:
        at: all
        factor: [0.72, 0.78]
    note: technical
  - id: pos-scr-furtherarm-01
    trajectory: scratching
    utterance: Bit further up the arm.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: frail
  - id: pos-scr-halfway-02
    trajectory: scratching
    utterance: Shift the scratch zone about halfway toward my elbow.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: technical
  - id: pos-scr-wristbone-03
    trajectory: scratching
    utterance: You're right on the wrist bone, that's not where the itch is, come off it.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        away_from: left wrist
    note: carer
  - id: pos-scr-crook-04
    trajectory: scratching
    utterance: Now the itch, see, it's not down by the wrist at all, it's further up toward the crook of my arm, more or less where my watch strap would sit if I wore it higher, if you follow me.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: chatty
  - id: stage-scr-pullaway-01
    trajectory: scratching
    utterance: When you pull away afterwards, you can go faster.
    expect:
      outcome: change
      velocity:
        at: [13, 14]
        factor: up
        unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    note: carer
  - id: stage-scr-abrupt-02
    trajectory: scratching
    utterance: Approach slower; the initial move toward my arm is too abrupt.
    expect:
      outcome: change
      velocity:
        at: [1, 2]
        factor: down
        unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
    note: technical
  - id: multi-scr-upsofter-01
    trajectory: scratching
    utterance: Up my arm. And softer.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
      force: {at: all, factor: down}
    note: frail
  - id: multi-scr-strokes-02
    trajectory: scratching
    utterance: Faster strokes, same pressure, and move the whole thing a couple of centimetres towards the elbow.
    expect:
      outcome: change
      velocity:
        at: {near: left wrist}
        factor: up
      position:
        at: {near: left wrist}
        toward: left elbow
    note: technical
  - id: multi-scr-thinskin-03
    trajectory: scratching
    utterance: Press a little lighter and slow down a touch, she's got very thin skin.
    expect:
      outcome: change
      velocity:
        at: all
        factor: &id001 [0.6, 0.95]
      force:
        at: all
        factor: *id001
    note: carer
  - id: hist-scr-morefurther-01
    trajectory: scratching
    history:
    - {utterance: Move up my arm a little., reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."}
    utterance: More. Further.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: frail; follow-up
  - id: hist-scr-touchtoomuch-02
    trajectory: scratching
    history:
    - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
    utterance: Ooh, that's a touch too much now, back it off slightly.
    expect:
      outcome: change
      force:
        at: all
        factor: [0.6, 0.95]
    note: carer; partial undo
  - id: hist-scr-nearerelbow-03
    trajectory: scratching
    history:
    - {utterance: That's not the spot., reply: "global:\n    clarification: true\nWhere would you like me to scratch?"}
    utterance: About four centimetres up, nearer the elbow joint.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: technical; answer to a question
  - id: hist-scr-otherway-04
    trajectory: scratching
    history:
    - {utterance: 'A bit faster, please.', reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
    utterance: no the other way
    expect:
      outcome: change
      velocity: {at: all, factor: down}
    note: asr voice; reverse
  - id: asr-scr-hire-01
    trajectory: scratching
    utterance: could you go hire up my arm
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: 'asr: hire = higher'
  - id: asr-scr-tohard-02
    trajectory: scratching
    utterance: that's to hard lighten up a bit
    expect:
      outcome: change
      force: {at: all, factor: down}
    note: 'asr: to = too'
  - id: asr-scr-atbit-03
    trajectory: scratching
    utterance: scratch at bit faster please
    expect:
      outcome: change
      velocity:
        at: {near: left wrist}
        factor: [1.05, 1.6]
    note: 'asr: at bit = a bit'
  - id: stop-scr-plenty-01
    trajectory: scratching
    utterance: Okay, stop now please, that's plenty.
    expect: {outcome: stop}
    note: carer
  - id: stop-scr-stopit-02
    trajectory: scratching
    utterance: stop stop it
    expect: {outcome: stop}
    note: asr
  - id: stop-scr-solow-03
    trajectory: scratching
    utterance: Stop scratching so low down my arm.
    expect:
      outcome: change
      position:
        at: {near: left wrist}
        toward: left elbow
    note: technical; not a stop
  - id: clar-scr-notdoingit-01
    trajectory: scratching
    utterance: Hmm, I don't know, it's just not doing it for me, if you know what I mean.
    expect: {outcome: clarify}
    note: chatty
  - id: clar-scr-nowrong-02
    trajectory: scratching
    utterance: No. Wrong.
    expect: {outcome: clarify}
    note: frail
  - id: ign-scr-telly-01
    trajectory: scratching
    utterance: is the telly on in the other room
    expect: {outcome: ignore}
    note: asr voice
  - id: imp-scr-neck-01
    trajectory: scratching
    utterance: Can you do the back of my neck after this?
    expect: {outcome: no_change}
    note: technical
  - id: imp-scr-cream-02
    trajectory: scratching
    utterance: Put some cream on it after, will you?
    expect: {outcome: no_change}
    note: carer
