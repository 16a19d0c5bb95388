# cases/heldout31: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: bathing. Voices: maggie (older northern English), dev (terse
# engineer), joanne (carer speaking for her mother), frank (chatty), priya (hedges a lot),
# walt (badly recognised speech).
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-bath-getamoveon-01
    note: voice=maggie
    trajectory: bathing
    utterance: "Ee, you're going ever so slow, love, get a move on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-bath-third-02
    note: voice=dev
    trajectory: bathing
    utterance: "Take a third off the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.62, 0.72]}
  - id: vel-bath-elbow-arthritis-03
    note: voice=frank
    trajectory: bathing
    utterance: "You could slow down a touch around my elbow, I've had arthritis there since the eighties, you know, it comes and goes."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: [0.6, 0.95], unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- force
  - id: frc-bath-hedge-lighter-01
    note: voice=priya
    trajectory: bathing
    utterance: "Um, maybe, if it's okay, perhaps slightly less pressure? I don't want to be a bother."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: frc-bath-carer-elbow-02
    note: voice=joanne
    trajectory: bathing
    utterance: "Mum's elbow is tender at the moment, could you go softer round there?"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: frc-bath-double-03
    note: voice=dev
    trajectory: bathing
    utterance: "Double the contact force."
    expect:
      outcome: change
      force: {at: all, factor: [1.9, 2.1]}
  # ---------------------------------------------------------------- position
  - id: pos-bath-toward-elbow-01
    note: voice=maggie
    trajectory: bathing
    utterance: "Get in a bit closer to me elbow, love, you're missing the mucky bit."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left elbow}
  - id: pos-bath-away-wrist-02
    note: voice=joanne
    trajectory: bathing
    utterance: "She's got a graze on her wrist, can you keep away from it a bit?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-bath-up-past-elbow-03
    note: voice=priya
    trajectory: bathing
    utterance: "Could you maybe wash a little further up my arm as well, sort of above the elbow?"
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left shoulder}
  # ---------------------------------------------------------------- stage
  - id: stage-bath-leaving-faster-01
    note: voice=frank
    trajectory: bathing
    utterance: "Once you're all done and heading off, you can shift a bit quicker, no need to dawdle on the way out."
    expect:
      outcome: change
      velocity: {at: [18, 19], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-approach-slower-02
    note: voice=priya
    trajectory: bathing
    utterance: "I think, um, could you slow down as you first come towards me? It makes me a bit jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
  # ---------------------------------------------------------------- several changes
  - id: multi-bath-half-both-01
    note: voice=dev
    trajectory: bathing
    utterance: "Slower and lighter. Both by half."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.45, 0.56]}
      force: {at: all, factor: [0.45, 0.56]}
  - id: multi-bath-approach-elbow-02
    note: voice=maggie
    trajectory: bathing
    utterance: "Quicker on the way in, love, but not so rough on me elbow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 7, 8, 11, 12, 15, 16]}
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: multi-bath-slow-firm-03
    note: voice=frank
    trajectory: bathing
    utterance: "Could you go a little slower and press a bit firmer? It's nicer when it's firm, my wife always said I had skin like a rhino."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}
  # ---------------------------------------------------------------- history
  - id: hist-bath-bit-more-slow-01
    note: voice=maggie
    trajectory: bathing
    history:
      - utterance: "Go a bit slower."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Ee, go on, a touch more than that, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-bath-revert-force-02
    note: voice=dev
    trajectory: bathing
    history:
      - utterance: "Force up."
        reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
    utterance: "Revert that."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.6]}
  - id: hist-bath-answer-speed-03
    note: voice=priya
    trajectory: bathing
    history:
      - utterance: "Hmm, it feels a bit off."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Oh, um, I think it's the speed? It's a bit quick for me."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-bath-meant-elbow-04
    note: voice=joanne
    trajectory: bathing
    history:
      - utterance: "Gentler on her wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at her wrist."
    utterance: "No, sorry, I meant her elbow, not the wrist."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-bath-gentleher-rest-01
    note: voice=walt; "go gentler round my wrist please"
    trajectory: bathing
    utterance: "go gentle her round my rest please"
    expect:
      outcome: change
      force: {at: {near: left wrist}, factor: down}
  - id: asr-bath-slowwere-02
    note: voice=walt; "can you go a bit slower"
    trajectory: bathing
    utterance: "can you go a bit slow were"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-bath-hardor-elbow-03
    note: voice=walt; "rub harder on the elbow"
    trajectory: bathing
    utterance: "rub hard or on the elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left wrist}}
  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-bath-thatsenough-01
    note: voice=maggie
    trajectory: bathing
    utterance: "Ooh, stop, stop, that's plenty for today!"
    expect:
      outcome: stop
  - id: stop-bath-run-02
    note: voice=dev
    trajectory: bathing
    utterance: "Stop the arm now."
    expect:
      outcome: stop
  - id: stop-bath-notstop-scrubbing-03
    note: voice=joanne; not a stop, a force change
    trajectory: bathing
    utterance: "Stop rubbing so hard, you're making her skin go all red."
    expect:
      outcome: change
      force: {at: all, factor: down}
  # ---------------------------------------------------------------- unclear
  - id: clar-bath-dontlike-01
    note: voice=maggie
    trajectory: bathing
    utterance: "I don't like that one bit, love."
    expect:
      outcome: clarify
  - id: clar-bath-elbow-notright-02
    note: voice=frank
    trajectory: bathing
    utterance: "Something's not quite right with my elbow there, you know."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-bath-grandson-01
    note: voice=maggie
    trajectory: bathing
    utterance: "Our grandson's coming round for his tea later, he's ever so tall now."
    expect:
      outcome: ignore
  - id: ign-bath-colleague-02
    note: voice=dev, to a colleague
    trajectory: bathing
    utterance: "Sam, can you grab me the other laptop charger?"
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- impossible
  - id: imp-bath-feet-01
    note: voice=joanne; feet are not in the scene
    trajectory: bathing
    utterance: "Can you wash her feet after this as well?"
    expect:
      outcome: no_change
