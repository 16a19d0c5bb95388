# cases/heldout57: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'bathing'. Voices are named in each case's note.
cases:
  - id: vel-bath-01
    trajectory: bathing
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Um, I don't know, could it maybe go just a tiny bit slower? If that's alright."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.96]}
  - id: vel-bath-02
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Eh, you're rushing like you've a bus to catch, love. Slow down a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-03
    trajectory: bathing
    note: "voice: Dev, terse lab engineer"
    utterance: "Run it fifty percent faster than this."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.45, 1.55]}
  - id: frc-bath-01
    trajectory: bathing
    note: "voice: Rosa, carer speaking for her father"
    utterance: "My dad says he can barely feel the cloth, can you press a bit harder for him?"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}
  - id: frc-bath-02
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    utterance: "Oh honey, that's way too rough, I bruise like a peach these days."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: frc-bath-03
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Don't press so hard round me elbow, it's been giving me gyp all week."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-04
    trajectory: bathing
    note: "voice: Dev, terse lab engineer"
    utterance: "Contact force at the wrist: double it."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.75, 2.1], unchanged: {near: left elbow}}
  - id: pos-bath-01
    trajectory: bathing
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "I'm not sure, but could you perhaps keep a bit more away from my elbow?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-bath-02
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    utterance: "You know what, you could come in closer to my wrist, you're kind of missing it."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  - id: pos-bath-03
    trajectory: bathing
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Can you go up his arm a bit further, past the elbow? That's where it's dry."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: stage-bath-01
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "When tha's coming at me to start, do it slower, it gives me a fright."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-02
    trajectory: bathing
    note: "voice: Dev, terse lab engineer"
    utterance: "After the last stroke, clear out faster. Wiping speed stays."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    utterance: "Could you slow it down and ease off the pressure too? I'm not in any hurry, believe me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-02
    trajectory: bathing
    note: "voice: Dev, terse lab engineer"
    utterance: "Faster overall, lighter at the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-01
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    history:
      - utterance: "Press a bit harder, love."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Aye, a smidge more than that."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}
  - id: hist-bath-02
    trajectory: bathing
    note: "voice: Rosa, carer speaking for her father"
    history:
      - utterance: "He wants it slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually no, put it back how it was, he's fine."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.7, 2.3]}
  - id: hist-bath-03
    trajectory: bathing
    note: "voice: Tom, hedges and apologises a lot"
    history:
      - utterance: "Maybe go gentler on my wrist?"
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Oh, sorry, no, I think I meant my elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: hist-bath-04
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    history:
      - utterance: "Ooh, hmm, I'm not so sure about this."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Oh, the pressing, I guess. On my arm."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-bath-01
    trajectory: bathing
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "could you go slow were its to quick"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-02
    trajectory: bathing
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "little more jen tell round my risk please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-03
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    utterance: "can you press a little hard or on my elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.03, 1.7], unchanged: {near: left wrist}}
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Ey up, stop, stop, that's me watch strap you've caught!"
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Sorry, can you please stop for a second?"
    expect:
      outcome: stop
  - id: stop-bath-03
    trajectory: bathing
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Stop scrubbing so hard, he's wincing."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Hmm. I don't know, that's... not really how I'd like it."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Summat's not right wi' me elbow there."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: Bev, chatty American retiree"
    utterance: "My grandson's getting married in June, did I tell you? Outdoors, in Vermont."
    expect:
      outcome: ignore
  - id: ign-bath-02
    trajectory: bathing
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Dad, shall I put the kettle on once this is done?"
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Can you make the water a bit warmer, it's nithering."
    expect:
      outcome: no_change
