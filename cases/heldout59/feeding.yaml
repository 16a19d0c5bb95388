# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
  - id: vel-feed-stone-cold-01
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "At this rate my soup'll be stone cold before it gets here, can you get a move on?"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: vel-feed-triple-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Run it at three times the current speed."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [2.7, 3.05]}}
  - id: vel-feed-hedge-face-03
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Could you slow down just a little when you bring it near my face? I get a bit nervous."
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": [0.6, 0.95], "unchanged": {"near": "bowl"}}}
  - id: vel-feed-wet-week-04
    trajectory: feeding
    note: "voice: Maggie"
    utterance: "Eeh, you're slower than a wet week, love, buck up a fair bit."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: frc-feed-carer-lips-01
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Mum says you're pushing the spoon against her lips too hard."
    expect: {"outcome": "change", "force": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: frc-feed-bowl-fifty-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Scoop force in the bowl, plus fifty percent."
    expect: {"outcome": "change", "force": {"at": {"near": "bowl"}, "factor": [1.35, 1.55], "unchanged": {"near": "mouth"}}}
  - id: frc-feed-scrape-firmer-03
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "You're barely getting anything on the spoon, you want to scrape the bottom of that bowl a bit firmer."
    expect: {"outcome": "change", "force": {"at": {"near": "bowl"}, "factor": "up", "unchanged": {"near": "mouth"}}}
  - id: pos-feed-nearer-mouth-01
    trajectory: feeding
    note: "voice: Maggie"
    utterance: "Bring it a bit nearer me mouth, love, I'm having to stretch me neck."
    expect: {"outcome": "change", "position": {"at": {"near": "mouth"}, "toward": "mouth"}}
  - id: pos-feed-hedge-crowded-02
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Sorry, could you perhaps not come quite so close to my face? It feels a little, um, crowded."
    expect: {"outcome": "change", "position": {"at": {"near": "mouth"}, "away_from": "mouth"}}
  - id: pos-feed-deeper-bowl-03
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Spoon isn't reaching the bottom of the bowl. Go deeper."
    expect: {"outcome": "change", "position": {"at": {"near": "bowl"}, "toward": "bowl"}}
  - id: stage-feed-slop-01
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "On the way up to my mouth you could go a good bit slower, I'm worried it'll slop over the side."
    expect: {"outcome": "change", "velocity": {"at": [6, 13, 20], "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: stage-feed-back-quicker-02
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Coming back to the bowl after each mouthful you can go quicker, it's only the trip to her mouth that needs to be slow."
    expect: {"outcome": "change", "velocity": {"at": [8, 15, 22], "factor": "up", "unchanged": {"near": "mouth"}}}
  - id: stage-feed-initial-03
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Slow the initial approach only."
    expect: {"outcome": "change", "velocity": {"at": [2], "factor": "down", "unchanged": {"near": "mouth"}}}
  - id: multi-feed-heron-01
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "Speed it up a bit generally, and come in closer to my mouth so I'm not leaning out like a heron."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.05, 1.6]}, "position": {"at": {"near": "mouth"}, "toward": "mouth"}}
  - id: multi-feed-transit-lips-02
    trajectory: feeding
    note: "voice: Dev"
    utterance: "Faster transit, lighter contact at the mouth."
    expect: {"outcome": "change", "velocity": {"at": [6, 13, 20], "factor": "up"}, "force": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: hist-feed-other-way-01
    trajectory: feeding
    note: "voice: Maggie"
    history:
      - utterance: "Go quicker."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "No, t'other way, love, that's far too fast for me."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: hist-feed-little-more-02
    trajectory: feeding
    note: "voice: Priya"
    history:
      - utterance: "Slow down near my mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
    utterance: "Maybe just a little more, if that's okay?"
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: hist-feed-clar-answer-03
    trajectory: feeding
    note: "voice: Rosa"
    history:
      - utterance: "Hmm, I'm not keen on that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "She says it's coming at her face too fast."
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "down"}}
  - id: asr-feed-soon-01
    trajectory: feeding
    note: "voice: Tom"
    utterance: "bring the soon closer to my mouth"
    expect: {"outcome": "change", "position": {"at": {"near": "mouth"}, "toward": "mouth"}}
  - id: asr-feed-fast-her-02
    trajectory: feeding
    note: "voice: Tom"
    utterance: "fast her please I'm hungry"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: asr-feed-bowel-03
    trajectory: feeding
    note: "voice: Tom"
    utterance: "go a bit easier scraping the bowel"
    expect: {"outcome": "change", "force": {"at": {"near": "bowl"}, "factor": [0.6, 0.95], "unchanged": {"near": "mouth"}}}
  - id: stop-feed-throat-01
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "Hang on, stop a minute, I've got something caught in my throat."
    expect: {"outcome": "stop"}
  - id: stop-feed-choking-02
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Oh stop, she's choking on it, stop!"
    expect: {"outcome": "stop"}
  - id: stop-feed-dawdling-03
    trajectory: feeding
    note: "voice: Maggie"
    utterance: "Stop dawdling, love, I'm fair clemmed."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: clar-feed-pass-off-01
    trajectory: feeding
    note: "voice: Dev"
    utterance: "That last pass looked off."
    expect: {"outcome": "clarify"}
  - id: clar-feed-hedge-mouth-02
    trajectory: feeding
    note: "voice: Priya"
    utterance: "Oh, um, I don't know, that's not quite how I'd like it near my mouth, I think?"
    expect: {"outcome": "clarify"}
  - id: ign-feed-leek-01
    trajectory: feeding
    note: "voice: Maggie"
    utterance: "This soup's champion, is it leek and potato?"
    expect: {"outcome": "no_change"}
  - id: ign-feed-navy-02
    trajectory: feeding
    note: "voice: Gerald"
    utterance: "I was a cook in the merchant navy, you know, porridge for two hundred men every morning."
    expect: {"outcome": "ignore"}
  - id: imp-feed-blow-01
    trajectory: feeding
    note: "voice: Rosa"
    utterance: "Can you blow on it first? It looks a bit hot for her."
    expect: {"outcome": "no_change"}
