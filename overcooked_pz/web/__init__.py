"""Play in the browser against an agent partner, and rate its instructions in a study.

``server`` serves the game page and its websocket, ``games`` holds one live game's rules of
play, ``recording`` keeps every game in SQLite and exports it as harness results, ``study``
serves the rating study and its report. Needs the ``web`` extra (aiohttp).
"""
