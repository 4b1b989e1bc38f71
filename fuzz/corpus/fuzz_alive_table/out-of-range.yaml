source: x
blink: {source: y, per_minute: 200}
