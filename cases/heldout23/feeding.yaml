# cases/heldout23: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-hungry-01
    trajectory: feeding
    utterance: Quicker. I'm hungry.
    expect:
      outcome: change
      velocity: {at: all, factor: up}
    note: frail
  - id: vel-feed-porridge-02
    trajectory: feeding
    utterance: I tell you what, at this rate my porridge will be stone cold before it gets anywhere near me, and I've been waiting since seven, so do get a move on.
    expect:
      outcome: change
      velocity: {at: all, factor: up}
    note: chatty
  - id: vel-feed-fifty-03
    trajectory: feeding
    utterance: Increase speed by fifty percent.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [1.45, 1.55]
    note: technical
  - id: frc-feed-lip-01
    trajectory: feeding
    utterance: You're pushing the spoon into my lip, ease the pressure at my mouth.
    expect:
      outcome: change
      force:
        at: {near: mouth}
        factor: down
        unchanged: {near: bowl}
    note: technical
  - id: frc-feed-scrape-02
    trajectory: feeding
    utterance: Give the bowl a slightly firmer scrape, there's loads left in the bottom.
    expect:
      outcome: change
      force:
        at: {near: bowl}
        factor: [1.05, 1.6]
        unchanged: {near: mouth}
    note: carer
  - id: pos-feed-cantreach-01
    trajectory: feeding
    utterance: Closer. Can't reach.
    expect:
      outcome: change
      position:
        at: {near: mouth}
        toward: mouth
    note: frail
  - id: pos-feed-nosebag-02
    trajectory: feeding
    utterance: You're coming right up to my face like that, I'm not a horse with a nosebag, keep it back a bit, would you.
    expect:
      outcome: change
      position:
        at: {near: mouth}
        away_from: mouth
    note: chatty
  - id: pos-feed-fewcm-03
    trajectory: feeding
    utterance: Bring the spoon a few centimetres nearer my mouth at the end of each trip.
    expect:
      outcome: change
      position:
        at: {near: mouth}
        toward: mouth
    note: technical
  - id: stage-feed-tripover-01
    trajectory: feeding
    utterance: Faster on the trip over to her mouth, she's fine with that bit.
    expect:
      outcome: change
      velocity:
        at: [6, 13, 20]
        factor: up
        unchanged: [3, 4, 10, 11, 17, 18]
    note: carer
  - id: stage-feed-returnleg-02
    trajectory: feeding
    utterance: Slow the return leg after each bite; the rest is fine.
    expect:
      outcome: change
      velocity:
        at: [8, 15, 22]
        factor: down
        unchanged: [6, 13, 20]
    note: technical
  - id: stage-feed-bringingup-03
    trajectory: feeding
    utterance: Take it slower bringing it up to me.
    expect:
      outcome: change
      velocity:
        at: [6, 13, 20]
        factor: down
        unchanged: [3, 4, 10, 11, 17, 18]
    note: frail
  - id: multi-feed-transfers-01
    trajectory: feeding
    utterance: Speed up the transfers and ease off the force at my lips.
    expect:
      outcome: change
      velocity:
        at: [6, 13, 20]
        factor: up
      force:
        at: {near: mouth}
        factor: down
        unchanged: {near: bowl}
    note: technical
  - id: multi-feed-slowcloser-02
    trajectory: feeding
    utterance: Slower. And closer.
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position:
        at: {near: mouth}
        toward: mouth
    note: frail
  - id: multi-feed-scoop-03
    trajectory: feeding
    utterance: Go a little quicker, and don't press so hard when you scoop.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [1.05, 1.6]
      force:
        at: {near: bowl}
        factor: down
        unchanged: {near: mouth}
    note: carer
  - id: hist-feed-shave-01
    trajectory: feeding
    history:
    - {utterance: 'Faster, please.', reply: "global:\n    velocity: 2.0\nI'm going faster."}
    utterance: Better, better, but you could still shave a bit more time off, I'm not getting any younger.
    expect:
      outcome: change
      velocity:
        at: all
        factor: [1.05, 1.8]
    note: chatty; follow-up
  - id: hist-feed-revert-02
    trajectory: feeding
    history:
    - {utterance: Come closer to my mouth., reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
    utterance: Revert that last position change.
    expect:
      outcome: change
      position:
        at: {near: mouth}
        away_from: mouth
    note: technical; undo
  - id: hist-feed-thespeed-03
    trajectory: feeding
    history:
    - {utterance: It's all a bit much., reply: "global:\n    clarification: true\nWhat feels like too much?"}
    utterance: The speed.
    expect:
      outcome: change
      velocity: {at: all, factor: down}
    note: frail; answer to a question
  - id: hist-feed-mouse-04
    trajectory: feeding
    history:
    - {utterance: Slower near the bowl., reply: "bowl:\n    velocity: 1/2.0\nI'm slowing down at the bowl."}
    utterance: no i said slower near my mouse
    expect:
      outcome: change
      velocity:
        at: {near: mouth}
        factor: down
    note: asr voice; re-target (mouse = mouth)
  - id: asr-feed-backof-01
    trajectory: feeding
    utterance: back of from my mouth a bit
    expect:
      outcome: change
      position:
        at: {near: mouth}
        away_from: mouth
    note: 'asr: of = off'
  - id: asr-feed-speedof-02
    trajectory: feeding
    utterance: speed of a bit would you
    expect:
      outcome: change
      velocity:
        at: all
        factor: [1.05, 1.6]
    note: 'asr: speed of = speed up'
  - id: asr-feed-bull-03
    trajectory: feeding
    utterance: dont dig so hard into the bull
    expect:
      outcome: change
      force:
        at: {near: bowl}
        factor: down
        unchanged: {near: mouth}
    note: 'asr: bull = bowl'
  - id: stop-feed-full-01
    trajectory: feeding
    utterance: Stop, please. I'm full.
    expect: {outcome: stop}
    note: frail
  - id: stop-feed-emergency-02
    trajectory: feeding
    utterance: Emergency stop.
    expect: {outcome: stop}
    note: technical
  - id: stop-feed-dawdling-03
    trajectory: feeding
    utterance: Stop dawdling between mouthfuls.
    expect:
      outcome: change
      velocity:
        at: [6, 13, 20]
        factor: up
    note: carer; not a stop
  - id: stop-feed-onmyaccount-04
    trajectory: feeding
    utterance: Don't stop on my account, I'm only coughing because a bit went down the wrong way.
    expect: {outcome: ignore}
    note: chatty; not a stop
  - id: clar-feed-face-01
    trajectory: feeding
    utterance: Hmm, she's pulling a face at that.
    expect: {outcome: clarify}
    note: carer
  - id: clar-feed-awkward-02
    trajectory: feeding
    utterance: That last one felt awkward.
    expect: {outcome: clarify}
    note: technical
  - id: ign-feed-door-01
    trajectory: feeding
    utterance: is that someone at the door
    expect: {outcome: ignore}
    note: asr voice
  - id: imp-feed-soldiers-01
    trajectory: feeding
    utterance: Could you cut the toast into soldiers for me?
    expect: {outcome: no_change}
    note: chatty
