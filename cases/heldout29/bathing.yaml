# cases/heldout29: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'bathing'
cases:
  - id: vel-bath-slower-01
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "Ey up, you're going like the clappers, slow down a bit, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-bath-pct-02
    trajectory: bathing
    note: "voice: terse lab engineer"
    utterance: "Increase speed twenty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.25]}
  - id: vel-bath-faster-03
    trajectory: bathing
    note: "voice: carer speaking for the person"
    utterance: "Mum thinks this is dragging on a bit, can you speed it up for her?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-elbow-04
    trajectory: bathing
    note: "voice: hesitant hedger"
    utterance: "Um, sorry, could you maybe go a little slower when you get round to the elbow? If that's okay."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-harder-01
    trajectory: bathing
    note: "voice: chatty American retiree"
    utterance: "Oh honey, you can press a whole lot harder than that, I'm not made of glass!"
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-bath-wrist-02
    trajectory: bathing
    note: "voice: carer speaking for the person"
    utterance: "Her wrist's quite tender since the fall, so go gentle just there."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: frc-bath-pct-03
    trajectory: bathing
    note: "voice: terse lab engineer"
    utterance: "Drop contact force by thirty percent."
    expect:
      outcome: change
      force: {at: all, factor: [0.65, 0.75]}
  - id: pos-bath-elbow-01
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "Can you keep nearer me elbow, love? You're missing half of it."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-wrist-away-02
    trajectory: bathing
    note: "voice: chatty American retiree"
    utterance: "Could you steer clear of my wrist a little? I've got a scratch there from the cat."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-up-03
    trajectory: bathing
    note: "voice: hesitant hedger"
    utterance: "I think, um, maybe go further up my arm? Like past the elbow, up toward the shoulder a bit?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  - id: pos-bath-down-04
    trajectory: bathing
    note: "voice: carer speaking for the person"
    utterance: "He'd rather you worked lower down his arm, more by the wrist."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left wrist}
  - id: stage-bath-approach-01
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "When you're coming down at me to start, take it slower, it gives me a fright."
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-retreat-02
    trajectory: bathing
    note: "voice: terse lab engineer"
    utterance: "After the last stroke, return to home position at double speed."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: [1.8, 2.2], unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-slow-soft-01
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "Slow down, pet, and don't scrub so hard, I'm not a dirty pan."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-bath-mixed-02
    trajectory: bathing
    note: "voice: terse lab engineer"
    utterance: "Global speed up fifty percent; elbow force, halve it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.4, 1.6]}
      force: {at: {near: left elbow}, factor: [0.4, 0.65], unchanged: {near: left wrist}}
  - id: hist-bath-more-01
    trajectory: bathing
    note: "voice: chatty American retiree"
    history:
      - utterance: "Could you press a bit firmer?"
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Mm, that's nicer, but I could take a bit more of that."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 2.0]}
  - id: hist-bath-undo-02
    trajectory: bathing
    note: "voice: hesitant hedger"
    history:
      - utterance: "Slower round my elbow, please."
        reply: "left elbow:\n    velocity: 1/2.0\nI'm slowing down at your elbow."
    utterance: "Actually, hmm, no, could you put it back how it was before?"
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: hist-bath-meant-03
    trajectory: bathing
    note: "voice: carer speaking for the person"
    history:
      - utterance: "Gentler on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "Oh sorry, no, I got muddled, it's her elbow that's sore, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  - id: asr-bath-slower-01
    trajectory: bathing
    note: "voice: badly recognised speech"
    utterance: "could you go a bit slow were please"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-wrist-02
    trajectory: bathing
    note: "voice: badly recognised speech"
    utterance: "bit more jen tell on my risk"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}
  - id: asr-bath-elbow-03
    trajectory: bathing
    note: "voice: badly recognised speech"
    utterance: "press hard her on the elbow its not getting it clean"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  - id: stop-bath-01
    trajectory: bathing
    note: "voice: chatty American retiree"
    utterance: "Whoa, whoa, stop! That's hurting me."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "That'll do, love, you can stop now."
    expect:
      outcome: stop
  - id: stop-bath-notstop-03
    trajectory: bathing
    note: "voice: hesitant hedger"
    utterance: "Could you stop rubbing quite so hard on my elbow? It's a bit much."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: clar-bath-01
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "Eh, I don't know, that feels a bit funny, like."
    expect:
      outcome: clarify
  - id: clar-bath-wrist-02
    trajectory: bathing
    note: "voice: chatty American retiree"
    utterance: "Hmm, my wrist... I don't know, something about it just isn't right."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    note: "voice: chatty American retiree"
    utterance: "My grandson's finally going to propose to his girlfriend at Thanksgiving, isn't that something?"
    expect:
      outcome: no_change
  - id: ign-bath-02
    trajectory: bathing
    note: "voice: older Yorkshire woman"
    utterance: "The nurse says me blood pressure were champion this morning."
    expect:
      outcome: ignore
  - id: imp-bath-soap-01
    trajectory: bathing
    note: "voice: carer speaking for the person"
    utterance: "Could you put a bit more soap on the flannel for him?"
    expect:
      outcome: no_change
