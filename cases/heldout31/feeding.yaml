# cases/heldout31: held-back set, never tune on it (see README.md)
# Part A, built-in scenario: feeding. Voices: maggie (older northern English), dev (terse
# engineer), joanne (carer speaking for the person), frank (chatty), priya (hedges a lot),
# walt (badly recognised speech).
cases:
  # ---------------------------------------------------------------- velocity
  - id: vel-feed-wiggle-on-01
    note: voice=frank
    trajectory: feeding
    utterance: "You can get a wiggle on with that spoon, I'm starving here, haven't eaten since breakfast."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-hedge-slower-02
    note: voice=priya
    trajectory: feeding
    utterance: "Um, it's maybe a tiny bit fast for me? Could you go just slightly slower?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-feed-halve-bowl-03
    note: voice=dev; landmark decay gives about 0.58 at the far scoop waypoints
    trajectory: feeding
    utterance: "Halve the speed near the bowl."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: [0.45, 0.7], unchanged: {near: mouth}}
  # ---------------------------------------------------------------- force
  - id: frc-feed-mouth-fifty-01
    note: voice=dev; landmark decay gives about 0.7 at the mouth waypoints
    trajectory: feeding
    utterance: "Reduce the contact force at the mouth by fifty percent."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [0.45, 0.75], unchanged: {near: bowl}}
  - id: frc-feed-carer-scoop-02
    note: voice=joanne
    trajectory: feeding
    utterance: "She likes a proper spoonful, could you press down into the bowl a bit more firmly?"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.05, 1.6], unchanged: {near: mouth}}
  - id: frc-feed-heavy-handed-03
    note: voice=maggie
    trajectory: feeding
    utterance: "Not so heavy-handed with the spoon, love, you nearly knocked me teeth out."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}
  # ---------------------------------------------------------------- position
  - id: pos-feed-closer-mouth-01
    note: voice=priya
    trajectory: feeding
    utterance: "Could you maybe bring it a little closer to my mouth? I have to lean forward quite a lot."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-carer-further-02
    note: voice=joanne
    trajectory: feeding
    utterance: "Keep the spoon a bit further from his mouth, he likes to take it off himself."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-higher-03
    note: voice=frank; frame up (an attraction to the mouth also lifts these waypoints)
    trajectory: feeding
    utterance: "Can you hold it a touch higher when it gets to me? I'm sitting up nice and tall today."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  # ---------------------------------------------------------------- stage
  - id: stage-feed-bringing-up-01
    note: voice=maggie; the trip from the bowl to the mouth
    trajectory: feeding
    utterance: "Take your time bringing it up to me, love, there's no rush."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-return-leg-02
    note: voice=dev
    trajectory: feeding
    utterance: "Return leg faster. Keep the mouth approach as is."
    expect:
      outcome: change
      velocity: {at: [22], factor: up, unchanged: [6, 13, 20]}
  # ---------------------------------------------------------------- several changes
  - id: multi-feed-thirty-pct-01
    note: voice=dev; landmark decay gives about 0.82 at the mouth waypoints
    trajectory: feeding
    utterance: "Speed down thirty percent, and thirty percent less force at the mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.65, 0.75]}
      force: {at: {near: mouth}, factor: [0.6, 0.9], unchanged: {near: bowl}}
  - id: multi-feed-carer-tired-02
    note: voice=joanne
    trajectory: feeding
    utterance: "Slower and gentler for her today, she's ever so tired."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: down}
  - id: multi-feed-faster-notclose-03
    note: voice=priya
    trajectory: feeding
    utterance: "Maybe a little faster, and, um, not quite so close to my mouth?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: {near: mouth}, away_from: mouth}
  # ---------------------------------------------------------------- history
  - id: hist-feed-tiny-more-01
    note: voice=priya
    trajectory: feeding
    history:
      - utterance: "Slow down a little."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Sorry, maybe a tiny bit more?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-feed-undo-close-02
    note: voice=frank
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "Undo that, it's right up my nose now."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-answer-quick-03
    note: voice=maggie
    trajectory: feeding
    history:
      - utterance: "That's not nice."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It's all just too quick for me, love."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-feed-less-than-that-04
    note: voice=joanne
    trajectory: feeding
    history:
      - utterance: "Press harder into the bowl."
        reply: "bowl:\n    force: 2.0\nI'm pressing harder into the bowl."
    utterance: "Less than that, actually, it's splashing."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-feed-mouse-01
    note: voice=walt; "back off a bit from my mouth"
    trajectory: feeding
    utterance: "back off a bit from my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-fastsir-02
    note: voice=walt; "go a bit faster please"
    trajectory: feeding
    utterance: "go a bit fast sir please"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: asr-feed-bull-03
    note: voice=walt; "slow down near the bowl"
    trajectory: feeding
    utterance: "slow down near the bull"
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  # ---------------------------------------------------------------- stop / not a stop
  - id: stop-feed-swallow-01
    note: voice=priya
    trajectory: feeding
    utterance: "Stop, please, I need to swallow first."
    expect:
      outcome: stop
  - id: stop-feed-coughing-02
    note: voice=joanne
    trajectory: feeding
    utterance: "Stop, stop, she's coughing!"
    expect:
      outcome: stop
  - id: stop-feed-notstop-face-03
    note: voice=frank; not a stop, a position change
    trajectory: feeding
    utterance: "Stop shoving it right up to my mouth, I can reach it myself, you know."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  # ---------------------------------------------------------------- unclear
  - id: clar-feed-notkeen-01
    note: voice=maggie
    trajectory: feeding
    utterance: "Ooh, I'm not keen on that, love."
    expect:
      outcome: clarify
  - id: clar-feed-mouthpass-02
    note: voice=dev
    trajectory: feeding
    utterance: "Something's off on the pass to the mouth."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-feed-hospital-food-01
    note: voice=frank
    trajectory: feeding
    utterance: "This is a lot better than hospital food, I'll tell you that for nothing."
    expect:
      outcome: ignore
  - id: ign-feed-carer-water-02
    note: voice=joanne, to her mother
    trajectory: feeding
    utterance: "Do you want a sip of water after this one, Mum?"
    expect:
      outcome: no_change
  # ---------------------------------------------------------------- impossible
  - id: imp-feed-blow-01
    note: voice=priya; the robot cannot cool the food
    trajectory: feeding
    utterance: "Would it be possible to, um, blow on it first? It's a bit hot."
    expect:
      outcome: no_change
