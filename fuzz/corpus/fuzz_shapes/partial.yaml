source: x
arkit: {jawOpen: {pose: {jaw_open: 1}, reason: r}}
oculus: {}
vrm: {aa: {class: A, reason: r}}
