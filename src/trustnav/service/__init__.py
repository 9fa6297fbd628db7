"""The HTTP service (``trustnav serve``): an authenticated JSON API and a web page.

Nothing here is imported by ``trustnav plan``; FastAPI and uvicorn load only when serving.
"""
