name: a
---
,
