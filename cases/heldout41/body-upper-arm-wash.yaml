# cases/heldout41: held-back set, never tune on it (see README.md)
# Scene: scenes/upper-arm-wash.yaml (framed). Approach 1-2, contact strips 3-5, 8-10, 13-15
# (elbow 3/8/13, upper arm 4/9/14, shoulder 5/10/15), retreat 16-18.
cases:
  # --- velocity ---------------------------------------------------------------------------
  - id: vel-uaw-abitslower-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Can you take it a bit slower, love? There's no rush."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: vel-uaw-getamoveon-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Get a move on, would you? I'm getting chilly sat here."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-uaw-fartooquick-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Steady on, that's far too quick for an old woman like me."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-uaw-elbow-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Go slower round the elbow, it's tender there."
    expect:
      outcome: change
      velocity: {at: {near: left elbow}, factor: down, unchanged: {near: left shoulder}}
  - id: vel-uaw-thirtypercent-05
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Speed it up by about thirty percent."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  # --- force ------------------------------------------------------------------------------
  - id: frc-uaw-properscrub-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Give it a proper scrub, you're barely touching me."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-uaw-bitrough-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Ooh, that's a bit rough."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-uaw-shoulder-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Lighter on the shoulder, I had a frozen shoulder last winter."
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left elbow}}
  - id: frc-uaw-elbowfirmer-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "You can press a little firmer at the elbow, the skin's all dry and flaky there."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: [1.05, 1.6], unchanged: {near: left shoulder}}
  - id: frc-uaw-skinoff-05
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Way too hard, you'll have my skin off!"
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  # --- position ---------------------------------------------------------------------------
  - id: pos-uaw-left-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Shift over to the left a touch, you keep missing the outside of my arm."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 13, 14, 15], direction: left}
  - id: pos-uaw-right-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Move a little to the right, more on the inside of the arm."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 13, 14, 15], direction: right}
  - id: pos-uaw-furtherup-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Can you go further up my arm? You're not getting the top bit."
    expect:
      outcome: change
      position: {at: {near: left elbow}, toward: left upper arm}
  - id: pos-uaw-awayelbow-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Keep off the crook of my elbow, I've a bruise there from the drip."
    expect:
      outcome: change
      position: {at: {near: left elbow}, away_from: left elbow}
  - id: pos-uaw-intoshoulder-05
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Get right in to the shoulder, that's where I get sweaty."
    expect:
      outcome: change
      position: {at: {near: left shoulder}, toward: left shoulder}
  - id: pos-uaw-lowerdown-06
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Spend more time lower down, nearer the elbow end."
    expect:
      outcome: change
      position: {at: {near: left upper arm}, toward: left elbow}
  # --- stage ------------------------------------------------------------------------------
  - id: stage-uaw-comingin-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Take it slower when you're coming in towards me, it makes me jumpy."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}
  - id: stage-uaw-whizzoff-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Once you're done with my arm, zip back out of the way a lot quicker."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: [1.8, 3.0], unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}
  - id: stage-uaw-easeaway-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Don't rush off at the end, ease away slowly."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: down, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}
  # --- multi ------------------------------------------------------------------------------
  - id: multi-uaw-slowscrub-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Slow down and scrub a bit harder, it's not getting the soap off."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: multi-uaw-elbowlight-speed-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Go lighter on the elbow, and speed the whole thing up a bit."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left shoulder}}
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: multi-uaw-leftsofter-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Bit more over to the left, and not so heavy-handed."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 13, 14, 15], direction: left}
      force: {at: all, factor: down}
  - id: multi-uaw-shoulderquickgentle-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "At the shoulder you can go quicker, but ease up on the pressure there."
    expect:
      outcome: change
      velocity: {at: {near: left shoulder}, factor: up, unchanged: {near: left elbow}}
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left elbow}}
  # --- history ----------------------------------------------------------------------------
  - id: hist-uaw-evenslower-01
    trajectory: scenes/upper-arm-wash.yaml
    history:
      - utterance: "Bit slower, please."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Even slower than that, if you can."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-uaw-putitback-02
    trajectory: scenes/upper-arm-wash.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Ooh, no, that's worse. Go back to what you had before."
    expect:
      outcome: change
      force: {at: all, factor: [0.4, 0.6]}
  - id: hist-uaw-answer-shoulder-03
    trajectory: scenes/upper-arm-wash.yaml
    history:
      - utterance: "My shoulder doesn't like that."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your shoulder?"
    utterance: "Just not so much pressure."
    expect:
      outcome: change
      force: {at: {near: left shoulder}, factor: down, unchanged: {near: left elbow}}
  - id: hist-uaw-otherway-04
    trajectory: scenes/upper-arm-wash.yaml
    history:
      - utterance: "Move it a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
    utterance: "Sorry, I meant the other way."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 13, 14, 15], direction: right}
  - id: hist-uaw-meantelbow-05
    trajectory: scenes/upper-arm-wash.yaml
    history:
      - utterance: "Go gentler on my shoulder."
        reply: "left shoulder:\n    force: 1/2.0\nI'll be gentler at your shoulder."
    utterance: "No, no, I meant the elbow, not the shoulder."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down}
  # --- speech recognition -----------------------------------------------------------------
  - id: asr-uaw-slowher-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "go a bit slow her with the flannel"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-uaw-hardorelbow-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "you can scrub hard are round the elbow"
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: up, unchanged: {near: left shoulder}}
  - id: asr-uaw-soldier-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "not so close to my soldier"
    expect:
      outcome: change
      position: {at: {near: left shoulder}, away_from: left shoulder}
  - id: asr-uaw-lift-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "move over to the lift a tad"
    expect:
      outcome: change
      position: {at: [3, 4, 5, 8, 9, 10, 13, 14, 15], direction: left}
  # --- stop -------------------------------------------------------------------------------
  - id: stop-uaw-cough-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Stop a minute, I need to cough."
    expect:
      outcome: stop
  - id: stop-uaw-stinging-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Oh stop, stop, stop, that's stinging!"
    expect:
      outcome: stop
  - id: stop-uaw-sitback-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Can you stop now please, I'd like to sit back."
    expect:
      outcome: stop
  - id: stop-uaw-notastop-04
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Stop going right up to my shoulder every time."
    expect:
      outcome: change
      position: {at: {near: left shoulder}, away_from: left shoulder}
  # --- clarify ----------------------------------------------------------------------------
  - id: clar-uaw-dontlike-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Hmm, I don't like that."
    expect:
      outcome: clarify
  - id: clar-uaw-elbowfunny-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "That feels a bit funny at the elbow."
    expect:
      outcome: clarify
  - id: clar-uaw-notlikethat-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Oh no, dear, not like that at all."
    expect:
      outcome: clarify
  # --- ignore -----------------------------------------------------------------------------
  - id: ign-uaw-daughter-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "My daughter's coming in this afternoon."
    expect:
      outcome: ignore
  - id: ign-uaw-lavender-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Is that the lavender soap? It smells lovely."
    expect:
      outcome: no_change
  - id: ign-uaw-nurse-03
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Nurse, could you pass me my glasses off the side?"
    expect:
      outcome: ignore
  # --- impossible -------------------------------------------------------------------------
  - id: imp-uaw-flannel-01
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "This flannel's freezing, warm it up, will you?"
    expect:
      outcome: no_change
  - id: imp-uaw-feet-02
    trajectory: scenes/upper-arm-wash.yaml
    utterance: "Could you give my feet a wash after this?"
    expect:
      outcome: no_change
