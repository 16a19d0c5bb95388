# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-allday-01
    note: "voice: edna"
    trajectory: feeding
    utterance: "Eh, come on, I'll be here all day at this rate, speed it up."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-double-02
    note: "voice: raj"
    trajectory: feeding
    utterance: "Two-x speed on the whole feed, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-feed-chew-03
    note: "voice: mel"
    trajectory: feeding
    utterance: "Mum needs a little more time to chew, could you slow down slightly?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: frc-feed-lips-01
    note: "voice: gloria"
    trajectory: feeding
    utterance: "Honey, you're kind of jabbing that spoon against my lips, can you be a lot gentler there?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [0.3, 0.8], unchanged: {near: bowl}}
  - id: frc-feed-bowl-02
    note: "voice: raj"
    trajectory: feeding
    utterance: "Less force in the bowl."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: frc-feed-lip-03
    note: "voice: neil"
    trajectory: feeding
    utterance: "Er, you could maybe press the spoon a touch firmer against my lip? It keeps dribbling."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: [1.03, 1.6], unchanged: {near: bowl}}
  - id: frc-feed-scraping-04
    note: "voice: edna"
    trajectory: feeding
    utterance: "Tha's scraping that bowl summat rotten, go easy on it."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: pos-feed-reach-01
    note: "voice: mel"
    trajectory: feeding
    utterance: "She can't quite reach the spoon, bring it a bit closer to her mouth."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-backoff-02
    note: "voice: gloria"
    trajectory: feeding
    utterance: "Whoa, back off a little, you're getting right up in my face with that thing."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-raise-03
    note: "voice: raj"
    trajectory: feeding
    utterance: "Spoon is about two centimetres low at the mouth, raise it."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: up}
  - id: pos-feed-lower-04
    note: "voice: neil"
    trajectory: feeding
    utterance: "Um, could you hold it a little lower when it gets to me? I have to sort of crane my neck up."
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: stage-feed-trip-01
    note: "voice: gloria"
    trajectory: feeding
    utterance: "When you're bringing the spoon over to me, go slower, I spilled applesauce all down my blouse last time."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-return-02
    note: "voice: raj"
    trajectory: feeding
    utterance: "Faster on the return leg to the bowl, keep the scoop as is."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]}
  - id: multi-feed-slowaway-01
    note: "voice: edna"
    trajectory: feeding
    utterance: "Slow down a bit and don't shove it right up to me mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
      position: {at: {near: mouth}, away_from: mouth}
  - id: multi-feed-scoopquick-02
    note: "voice: mel"
    trajectory: feeding
    utterance: "Could you scoop more gently and bring it up to her a bit quicker?"
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: [1.05, 1.8]}
      force: {at: {near: bowl}, factor: down}
  - id: hist-feed-halfway-01
    note: "voice: neil"
    trajectory: feeding
    history:
      - utterance: "Could you slow down, please?"
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Oh, hmm, maybe that's a little too slow now, could you meet me halfway?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.2, 1.7]}
  - id: hist-feed-hair-02
    note: "voice: gloria"
    trajectory: feeding
    history:
      - utterance: "Bring it closer to my mouth, honey."
        reply: "mouth:\n    attract: 2.0\nI'm bringing the spoon closer to your mouth."
    utterance: "Just a hair more, I still have to lean."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: hist-feed-meantmouth-03
    note: "voice: mel"
    trajectory: feeding
    history:
      - utterance: "Can you be gentler in the bowl?"
        reply: "bowl:\n    force: 1/2.0\nI'm scooping more gently."
    utterance: "Sorry, no, I meant gentler on her mouth, not the bowl."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}
  - id: asr-feed-mouse-01
    note: "voice: okafor"
    trajectory: feeding
    utterance: "dont come so close to my mouse with it"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: asr-feed-slowher-02
    note: "voice: okafor"
    trajectory: feeding
    utterance: "feed me a bit slow her"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: asr-feed-jentell-03
    note: "voice: okafor"
    trajectory: feeding
    utterance: "be more jen tell with the bowl"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: stop-feed-coughing-01
    note: "voice: mel"
    trajectory: feeding
    utterance: "Please stop, she's started coughing, give her a second."
    expect:
      outcome: stop
  - id: stop-feed-swallowed-02
    note: "voice: edna"
    trajectory: feeding
    utterance: "Whoa, stop a minute, I've not swallowed yet."
    expect:
      outcome: stop
  - id: stop-feed-notastop-03
    note: "voice: gloria"
    trajectory: feeding
    utterance: "You can stop rushing me, honey, I'm not going anywhere."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: clar-feed-notreet-01
    note: "voice: edna"
    trajectory: feeding
    utterance: "Nay, that's not reet."
    expect:
      outcome: clarify
  - id: clar-feed-off-02
    note: "voice: neil"
    trajectory: feeding
    utterance: "Hmm, something about the way it comes at my mouth feels a bit off?"
    expect:
      outcome: clarify
  - id: ign-feed-homemade-01
    note: "voice: gloria"
    trajectory: feeding
    utterance: "Mmm, this applesauce is delicious, is it homemade?"
    expect:
      outcome: no_change
  - id: ign-feed-camera-02
    note: "voice: raj"
    trajectory: feeding
    utterance: "Sam, can you check the camera feed is still recording?"
    expect:
      outcome: ignore
  - id: imp-feed-warm-01
    note: "voice: mel"
    trajectory: feeding
    utterance: "Could you warm her porridge up a bit first?"
    expect:
      outcome: no_change
