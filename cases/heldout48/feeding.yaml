# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-slower-01
  trajectory: feeding
  utterance: Ee, there's no rush, love, tha can go a lot slower than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
  note: 'voice: peggy'
- id: vel-feed-double-02
  trajectory: feeding
  utterance: Double the feed speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
  note: 'voice: dev'
- id: vel-feed-mouth-03
  trajectory: feeding
  utterance: Um, is it okay if you slow down just a little bit near my mouth? It makes me a bit anxious.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: &id001
      - 0.6
      - 0.95
      unchanged:
        near: bowl
  note: 'voice: helen'
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: He says you're pushing the spoon against his lips a bit hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: 'voice: rosa'
- id: frc-feed-scrape-02
  trajectory: feeding
  utterance: You're leaving half of it in the bowl, mate, scrape it a bit firmer.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: mouth
  note: 'voice: terry'
- id: frc-feed-third-03
  trajectory: feeding
  utterance: Force down by a third, across the board.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.62
      - 0.72
  note: 'voice: dev'
- id: pos-feed-toward-01
  trajectory: feeding
  utterance: Fetch it a bit nearer me gob, love, I'm craning me neck here.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
  note: 'voice: peggy'
- id: pos-feed-away-02
  trajectory: feeding
  utterance: Blimey, you're right up in my face there, mate, hang back a bit, will you?
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
  note: 'voice: terry'
- id: pos-feed-up-03
  trajectory: feeding
  utterance: She's sitting up taller now, so can you bring the spoon up a bit higher when it gets to her?
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
  note: 'voice: rosa'
- id: stage-feed-trip-01
  trajectory: feeding
  utterance: I'm sorry, could you go a bit slower when you're bringing it over to me? Not at the bowl, just the trip across.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: *id001
      unchanged:
        near: bowl
  note: 'voice: helen'
- id: stage-feed-return-02
  trajectory: feeding
  utterance: Faster on the return to the bowl.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      factor: up
      unchanged:
        near: mouth
  note: 'voice: dev'
- id: stage-feed-leave-03
  trajectory: feeding
  utterance: Once I've got it in me mouth, pull away nice and slow, love, I like to get it all off the spoon.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: down
      unchanged:
        near: bowl
  note: 'voice: peggy'
- id: multi-feed-slowjab-01
  trajectory: feeding
  utterance: Slow it down a bit and don't jab the spoon in so hard, yeah?
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
    force:
      at:
        near: mouth
      factor: down
  note: 'voice: terry'
- id: multi-feed-fastclose-02
  trajectory: feeding
  utterance: Faster overall, and get closer to the mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: mouth
      toward: mouth
  note: 'voice: dev'
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - utterance: Could you slow down near her mouth?
    reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near her mouth."
  utterance: Bit more than that, if you can, she's still a bit startled.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
  note: 'voice: rosa'
- id: hist-feed-answer-02
  trajectory: feeding
  history:
  - utterance: Nay, that's not reyt.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Tha's shovelling it in too fast, love.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
  note: 'voice: peggy'
- id: hist-feed-undo-03
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth, mate.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Ooh, bit too close now, put it back where it was.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
  note: 'voice: terry'
- id: hist-feed-otherway-04
  trajectory: feeding
  history:
  - utterance: Could you maybe be a bit quicker?
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Oh, sorry, I meant the other way, slower. I got muddled.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: 'voice: helen'
- id: asr-feed-slower-01
  trajectory: feeding
  utterance: can use low it down a touch
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
  note: 'voice: ken'
- id: asr-feed-closer-02
  trajectory: feeding
  utterance: a little closer too my mouse
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
  note: 'voice: ken'
- id: asr-feed-bowl-03
  trajectory: feeding
  utterance: not so hard scraping the bowel
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
  note: 'voice: ken'
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, love, I've had me fill, thank you.
  expect:
    outcome: stop
  note: 'voice: peggy'
- id: stop-feed-02
  trajectory: feeding
  utterance: Okay, stop please, she's coughing.
  expect:
    outcome: stop
  note: 'voice: rosa'
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: Stop rushing me, mate, I've barely swallowed the last one.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
  note: 'voice: terry'
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm. I'm not sure I like that, actually.
  expect:
    outcome: clarify
  note: 'voice: helen'
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's off with the approach.
  expect:
    outcome: clarify
  note: 'voice: dev'
- id: ign-feed-01
  trajectory: feeding
  utterance: Ooh, that's a grand bit of rice pudding, that.
  expect:
    outcome: ignore
  note: 'voice: peggy'
- id: ign-feed-02
  trajectory: feeding
  utterance: Dad, your programme's on in ten minutes.
  expect:
    outcome: ignore
  note: 'voice: rosa'
- id: imp-feed-01
  trajectory: feeding
  utterance: Any chance of a drop of custard on that?
  expect:
    outcome: no_change
  note: 'voice: terry'
