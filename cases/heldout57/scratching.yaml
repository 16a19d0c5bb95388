# cases/heldout57: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'scratching'. Voices are named in each case's note.
cases:
  - id: vel-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "Ooh, you could go quite a bit quicker, it's tickly when it's that slow."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 3.0]}
  - id: vel-scr-02
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    utterance: "Cut speed in half, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.55]}
  - id: vel-scr-03
    trajectory: scratching
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "It's maybe, I dunno, a little fast? Could you possibly slow it a touch?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.96]}
  - id: frc-scr-01
    trajectory: scratching
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Tha can scratch harder than that, love, I can't feel owt."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-02
    trajectory: scratching
    note: "voice: Rosa, carer speaking for her father"
    utterance: "He's got very thin skin, so a lot lighter, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-scr-03
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    utterance: "Reduce force twenty percent."
    expect:
      outcome: change
      force: {at: all, factor: [0.77, 0.83]}
  - id: pos-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "Could you scoot up my arm a little? The itch is more up toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-02
    trajectory: scratching
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "I'm sorry, it's maybe not quite on the itch... a bit higher up my arm, I think?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-03
    trajectory: scratching
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Don't keep on right at me wrist bone, shift off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-04
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    utterance: "Move the scratch zone proximally, toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "When you're coming in to start, could you come in slower? It's a little spooky."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-02
    trajectory: scratching
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Once you've finished the scratching you can pull away quicker, he doesn't mind."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-01
    trajectory: scratching
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Slower, and a bit harder, that's how I like it scratched."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.7]}
  - id: multi-scr-02
    trajectory: scratching
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Maybe a bit further up toward the elbow, and, um, a little softer too?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
      force: {at: all, factor: [0.6, 0.96]}
  - id: hist-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    history:
      - utterance: "Could you move up my arm a little?"
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "Just a teeny bit more, hon."
    expect:
      outcome: change
      position: {at: {closest: left elbow, count: 5}, toward: left elbow}
  - id: hist-scr-02
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    history:
      - utterance: "Speed up 2x."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Roll back the speed change."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.43, 0.57]}
  - id: hist-scr-03
    trajectory: scratching
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    history:
      - utterance: "Go a bit further up, love."
        reply: "left elbow:\n    attract: 1.5\nI'm moving a little further up your arm."
    utterance: "Nay, t'other way, back down towards me wrist."
    expect:
      outcome: change
      position: {at: {closest: left elbow, count: 3}, away_from: left elbow}
  - id: hist-scr-04
    trajectory: scratching
    note: "voice: Rosa, carer speaking for her father"
    history:
      - utterance: "He says that's not it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Where you're scratching. It's not on the itchy bit, that's nearer his elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-01
    trajectory: scratching
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "go at it a bit hard her please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}
  - id: asr-scr-02
    trajectory: scratching
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "shift it up to wards my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-03
    trajectory: scratching
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "sorry that's weigh too hard on my wrist"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: stop-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "Okay, okay, stop, that's plenty, the itch is gone!"
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Please stop now, he needs the loo."
    expect:
      outcome: stop
  - id: stop-scr-03
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    utterance: "Stop sitting right on the wrist bone, keep clear of it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: clar-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "Hmm, nope, that's just not doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    note: "voice: Rosa, carer speaking for her father"
    utterance: "He's pulling a face, something's not right."
    expect:
      outcome: clarify
  - id: ign-scr-01
    trajectory: scratching
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Ooh, me knees are playing up wi' this weather."
    expect:
      outcome: no_change
  - id: ign-scr-02
    trajectory: scratching
    note: "voice: Dev, terse lab engineer"
    utterance: "Hey Sam, can you grab the other camera off the bench?"
    expect:
      outcome: ignore
  - id: imp-scr-01
    trajectory: scratching
    note: "voice: Bev, chatty American retiree"
    utterance: "Can you scratch my ankle next? That's itchy too."
    expect:
      outcome: no_change
