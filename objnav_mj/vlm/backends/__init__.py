"""VLM backends: prior (offline scorer), uniform, openai (any compatible server), hf, replay.

Each module is imported only when its backend is made, so the `openai` client and torch load
only when they are used.
"""
