# cases/heldout42: held-back set, never tune on it (see README.md)
# Part A, built-in scenario "bathing" (wipe the left forearm, wrist to elbow, four strokes).
# Voices: an older Yorkshire woman, a terse lab engineer, a carer speaking for a client,
# a chatty American retiree, a hedging Englishman, a badly recognised speaker (asr-).
cases:
  # --- velocity -------------------------------------------------------------------------------
  - id: vel-bath-rushing-01
    trajectory: bathing
    utterance: "Ee love, you're rushing at it. Could you slow down a bit?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-bath-fifty-02
    trajectory: bathing
    utterance: "Speed: plus fifty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.45, 1.55]}
  - id: vel-bath-alldaylong-03
    trajectory: bathing
    utterance: "Oh, you can go a whole lot quicker than that, honey, we'll be here all day!"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}

  # --- force ----------------------------------------------------------------------------------
  - id: frc-bath-easeoff-01
    trajectory: bathing
    utterance: "She's wincing a bit, could you ease off the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-bath-tickling-02
    trajectory: bathing
    utterance: "You can scrub a bit harder than that, love, it's only tickling."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-bath-tender-wrist-03
    trajectory: bathing
    utterance: "Um, I wonder if you could maybe be a touch lighter around the wrist? It's a bit tender."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: [0.6, 0.95], unchanged: {near: left elbow}}
  - id: frc-bath-double-elbow-04
    trajectory: bathing
    utterance: "Double the force at the elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.8, 2.1], unchanged: {near: left wrist}}

  # --- position -------------------------------------------------------------------------------
  - id: pos-bath-up-arm-01
    trajectory: bathing
    utterance: "Sweetie, could you work a little further up my arm? You're spending all your time down by the wrist."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-bath-graze-02
    trajectory: bathing
    utterance: "He's got a graze on his wrist, so keep clear of it if you can."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-into-elbow-03
    trajectory: bathing
    utterance: "You're not getting right into the elbow, love. Come in closer there."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}

  # --- stage ----------------------------------------------------------------------------------
  - id: stage-bath-retreat-01
    trajectory: bathing
    utterance: "Retreat faster after the final stroke."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: {near: left wrist}}
  - id: stage-bath-approach-02
    trajectory: bathing
    utterance: "I think perhaps, when you're first coming towards me, you could come in a bit more slowly? It makes me jump a little."
    expect:
      outcome: change
      velocity: {at: [2], factor: [0.6, 0.95], unchanged: {near: left wrist}}
  - id: stage-bath-between-wipes-03
    trajectory: bathing
    utterance: "When you lift that cloth off my arm between wipes, you can zip along a bit faster, no need to dawdle."
    expect:
      outcome: change
      velocity: {at: [5, 9, 13], factor: up, unchanged: {near: left wrist}}

  # --- several changes ------------------------------------------------------------------------
  - id: multi-bath-slower-softer-01
    trajectory: bathing
    utterance: "She'd like it slower and a bit softer, please."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [0.6, 0.95]}
  - id: multi-bath-scopes-02
    trajectory: bathing
    utterance: "Global speed up, force at wrist down."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}

  # --- history --------------------------------------------------------------------------------
  - id: hist-bath-bit-more-01
    trajectory: bathing
    history:
      - utterance: "Go a bit slower, would you?"
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Ee, a smidge more than that, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-how-it-was-02
    trajectory: bathing
    history:
      - utterance: "Could you press a little harder on my elbow?"
        reply: "left elbow:\n    force: 1.5\nI'm pressing a little harder at your elbow."
    utterance: "Oh, hmm, actually, I think I preferred it how it was before, if that's alright."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: hist-bath-meant-elbow-03
    trajectory: bathing
    history:
      - utterance: "Be gentler on his wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at his wrist."
    utterance: "Sorry, no, I meant his elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}

  # --- speech recognition damage --------------------------------------------------------------
  - id: asr-bath-rest-01
    trajectory: bathing
    utterance: "can you be gentle on my rest"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: asr-bath-slow-were-02
    trajectory: bathing
    utterance: "slow were please your going to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: asr-bath-hard-a-03
    trajectory: bathing
    utterance: "you can scrub a bit hard a then that"
    expect:
      outcome: change
      force: {at: all, factor: up}

  # --- stop and not-a-stop --------------------------------------------------------------------
  - id: stop-bath-stinging-01
    trajectory: bathing
    utterance: "Whoa, whoa, stop, stop! That's stinging!"
    expect:
      outcome: stop
  - id: stop-bath-nose-02
    trajectory: bathing
    utterance: "Eh, stop a minute, love, me nose is itching."
    expect:
      outcome: stop
  - id: stop-bath-not-a-stop-03
    trajectory: bathing
    utterance: "Stop rubbing so hard on her wrist, it's going red."
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down, unchanged: {near: left elbow}}

  # --- unclear --------------------------------------------------------------------------------
  - id: clar-bath-not-quite-01
    trajectory: bathing
    utterance: "Hmm. I'm not sure that's quite... no, something's not quite right."
    expect:
      outcome: clarify
  - id: clar-bath-weird-elbow-02
    trajectory: bathing
    utterance: "Ooh, that feels kinda weird on my elbow."
    expect:
      outcome: clarify

  # --- small talk -----------------------------------------------------------------------------
  - id: ign-bath-cottage-pie-01
    trajectory: bathing
    utterance: "Our Sandra's bringing a cottage pie round tonight."
    expect:
      outcome: ignore
  - id: ign-bath-laptop-02
    trajectory: bathing
    utterance: "Can you hand me the other laptop, Sam?"
    expect:
      outcome: ignore

  # --- impossible -----------------------------------------------------------------------------
  - id: imp-bath-warm-water-01
    trajectory: bathing
    utterance: "Could you warm the water up a bit for her? She's shivering."
    expect:
      outcome: no_change
