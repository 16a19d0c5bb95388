# cases/heldout26: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-01
    trajectory: bathing
    note: "frail older person"
    utterance: "Too quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-02
    trajectory: bathing
    note: "nurse"
    utterance: "Can we pick up the pace a bit? I've got four more to see before lunch."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-bath-03
    trajectory: bathing
    note: "younger disabled person, precise"
    utterance: "Cut the speed by about a third, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.72]}
  - id: frc-bath-01
    trajectory: bathing
    note: "chatty retired woman; 'elbow grease' is an idiom, so the change is global"
    utterance: "I can hardly feel that flannel, to be honest, it's like being tickled with a feather duster, you could put an awful lot more elbow grease into it, dear."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-02
    trajectory: bathing
    note: "younger disabled person, precise"
    utterance: "Less pressure at the elbow. The wrist is fine as it is."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-03
    trajectory: bathing
    note: "nurse"
    utterance: "Firmer over the wrist, there's dried soap there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: up, unchanged: {near: left elbow}}
  - id: frc-bath-04
    trajectory: bathing
    note: "family member, American"
    utterance: "My dad bruises really easily, so you need to go way lighter with the scrubbing."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: pos-bath-01
    trajectory: bathing
    note: "younger disabled person, precise"
    utterance: "Carry on past the elbow, up toward my shoulder."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-02
    trajectory: bathing
    note: "frail older person"
    utterance: "Wrist's sore. Keep off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-03
    trajectory: bathing
    note: "family member"
    utterance: "Could you get right into the crook of her elbow? That's where she gets sweaty."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: stage-bath-01
    trajectory: bathing
    note: "nurse; retreat after the last stroke"
    utterance: "No need to hang about on the way out once you've finished."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [1, 2, 3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-02
    trajectory: bathing
    note: "chatty retired woman; approach"
    utterance: "Could you come in a bit slower at the start, love? It gives me a fright when it swoops in at me like that."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    note: "younger disabled person, precise"
    utterance: "Slower, and a touch more pressure."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-bath-02
    trajectory: bathing
    note: "nurse"
    utterance: "Go quicker overall, but ease off at the elbow."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-03
    trajectory: bathing
    note: "chatty retired woman"
    utterance: "Oh that's nicer, dear, though if you could press a little firmer on my wrist and keep away from the elbow a bit, the bone sticks out there, you see."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [1.05, 1.6], unchanged: {near: left elbow}}
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: hist-bath-01
    trajectory: bathing
    note: "frail older person; follow-up"
    history:
      - utterance: "A bit gentler, please."
        reply: "global:\n    force: 1/1.5\nI'm being a little gentler."
    utterance: "Still too rough."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-bath-02
    trajectory: bathing
    note: "chatty retired woman; undo"
    history:
      - utterance: "Faster please, I'm getting cold sat here."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Ooh no, that's far too fast now, can you put it back how it was?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-bath-03
    trajectory: bathing
    note: "younger disabled person; answer to the clarifying question"
    history:
      - utterance: "I don't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's digging in at the elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-04
    trajectory: bathing
    note: "family member; correction of the landmark"
    history:
      - utterance: "Press harder on her wrist."
        reply: "left wrist:\n    force: 2.0\nI'm pressing harder at your wrist."
    utterance: "Sorry, I meant her elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up}
  - id: asr-bath-01
    trajectory: bathing
    note: "speech recognition, noisy room: gentle, wrist"
    utterance: "could you be more jen tell on my risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-02
    trajectory: bathing
    note: "speech recognition, noisy room: slower, too fast"
    utterance: "go slow were please its to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-03
    trajectory: bathing
    note: "speech recognition, noisy room: harder, elbow"
    utterance: "press hard her around my el bow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-01
    trajectory: bathing
    note: "frail older person; explicit stop"
    utterance: "Ow! Stop, stop, that's hurting."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    note: "younger person, American; not a stop"
    utterance: "Stop scrubbing so hard, you're going to take my skin off."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: stop-bath-03
    trajectory: bathing
    note: "chatty retired woman; praise, not a stop"
    utterance: "Oh, don't stop, that's lovely."
    expect:
      outcome: ignore
  - id: clar-bath-01
    trajectory: bathing
    note: "chatty retired woman; unclear complaint"
    utterance: "Hmm, that's not how the girls usually do it."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    note: "younger disabled person; unclear, names a landmark"
    utterance: "There's something not quite right about my elbow, the way you're doing it."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    note: "chatty retired woman; small talk"
    utterance: "My granddaughter's coming round later with the little ones, she's ever so good to me."
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    note: "nurse; the back is not in the scene"
    utterance: "When you've done that arm, give her back a going-over as well."
    expect:
      outcome: no_change
