# cases/dev4: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-starving-01
    trajectory: feeding
    utterance: "Could you bring it a bit quicker, I'm starving and this is taking all day."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-feed-nervous-02
    trajectory: feeding
    utterance: "Right near my mouth, can you go really slow, I get nervous with the spoon."
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: vel-feed-teatime-03
    trajectory: feeding
    utterance: "Double the speed, love, we'll be here till teatime otherwise."
    expect: {outcome: change, velocity: {at: all, factor: [1.9, 2.1]}}
  - id: frc-feed-lip-04
    trajectory: feeding
    utterance: "You're jabbing the spoon against my lip, lighter please."
    expect: {outcome: change, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: frc-feed-scrape-05
    trajectory: feeding
    utterance: "Scrape the bottom of the bowl properly, press down harder, you're leaving half of it."
    expect: {outcome: change, force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}}
  - id: pos-feed-lean-06
    trajectory: feeding
    utterance: "Could you bring it just a little bit closer to my mouth, dear, only I'm having to lean right forward and my back's not what it was."
    expect: {outcome: change, position: {at: {near: mouth}, toward: mouth}}
  - id: pos-feed-face-07
    trajectory: feeding
    utterance: "Don't bring it right up in my face like that, hold it back a bit further."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: pos-feed-taller-08
    trajectory: feeding
    utterance: "Can you hold the spoon a bit higher when it gets to me? I'm sat up taller than you think."
    expect: {outcome: change, position: {at: {near: mouth}, direction: up}}
  - id: stage-feed-wobble-09
    trajectory: feeding
    utterance: "On the way up to my mouth could you go slower, it wobbles and I'm scared it'll spill."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}}
  - id: stage-feed-hang-10
    trajectory: feeding
    utterance: "After I've had my mouthful you can take the spoon away quicker, no need to hang about."
    expect: {outcome: change, velocity: {at: [8, 15, 22], factor: up, unchanged: {near: bowl}}}
  - id: multi-feed-poke-11
    trajectory: feeding
    utterance: "Slower, and not quite so close to my mouth, please, I keep thinking you'll poke me."
    expect: {outcome: change, velocity: {at: all, factor: down}, position: {at: {near: mouth}, away_from: mouth}}
  - id: multi-feed-lips-12
    trajectory: feeding
    utterance: "You can scoop quicker in the bowl, but be gentler when it touches my lips."
    expect: {outcome: change, velocity: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}, force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: hist-feed-between-13
    trajectory: feeding
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, actually that's too slow now, somewhere in between."
    expect: {outcome: change, velocity: {at: all, factor: [1.15, 1.75]}}
  - id: hist-feed-otherway-14
    trajectory: feeding
    history:
      - utterance: "Come closer to my mouth."
        reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
    utterance: "No, the other way, further away."
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: hist-feed-comingatme-15
    trajectory: feeding
    history:
      - utterance: "That's not how I like it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Just slower when it's coming at me."
    expect: {outcome: change, velocity: {at: [6, 13, 20], factor: down, unchanged: {near: bowl}}}
  - id: asr-feed-mouse-16
    trajectory: feeding
    utterance: "not so close to my mouse"
    expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}
  - id: asr-feed-dine-17
    trajectory: feeding
    utterance: "slow dine when you get near my face"
    expect: {outcome: change, velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}}
  - id: asr-feed-spun-18
    trajectory: feeding
    utterance: "could you go a bit faster with the spun"
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: stop-feed-full-19
    trajectory: feeding
    utterance: "Stop, I've had enough now, I'm full."
    expect: {outcome: stop}
  - id: stop-feed-rushing-20
    trajectory: feeding
    utterance: "Stop rushing me, I've barely swallowed the last lot."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: stop-feed-breath-21
    trajectory: feeding
    utterance: "Don't stop on my account, I'm just catching my breath."
    expect: {outcome: ignore}
  - id: clar-feed-husband-22
    trajectory: feeding
    utterance: "Ugh, no, that's not how my husband used to do it."
    expect: {outcome: clarify}
  - id: clar-feed-off-23
    trajectory: feeding
    utterance: "Something's off with the spoon."
    expect: {outcome: clarify}
  - id: ign-feed-pear-24
    trajectory: feeding
    utterance: "Is this the apple or the pear? Tastes like apple to me."
    expect: {outcome: ignore}
  - id: imp-feed-blow-25
    trajectory: feeding
    utterance: "Could you blow on it first, it's too hot."
    expect: {outcome: no_change}
  - id: imp-feed-chin-26
    trajectory: feeding
    utterance: "Can you wipe my chin, I've dribbled a bit."
    expect: {outcome: no_change}
