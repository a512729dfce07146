/* xdnd_drop WINDOW X Y TEXT: drops TEXT (as text/uri-list) on an X window at root
 * coordinates X, Y, speaking the XDND protocol (version 4) as a file manager would:
 * XdndEnter, XdndPosition until XdndStatus, XdndDrop, answer the target's request for
 * the XdndSelection, wait for XdndFinished. Exit 0 when the target accepted and
 * finished, 1 when it refused, 2 on a timeout or a usage error. xdotool cannot do this. */
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <sys/time.h>

static Display* dpy;
static Atom a_enter, a_position, a_status, a_drop, a_finished, a_selection, a_action_copy, a_uri_list, a_aware;

static void send_client(Window target, Window source, Atom type, long l1, long l2, long l3, long l4) {
  XEvent e;
  memset(&e, 0, sizeof e);
  e.xclient.type = ClientMessage;
  e.xclient.display = dpy;
  e.xclient.window = target;
  e.xclient.message_type = type;
  e.xclient.format = 32;
  e.xclient.data.l[0] = (long)source;
  e.xclient.data.l[1] = l1;
  e.xclient.data.l[2] = l2;
  e.xclient.data.l[3] = l3;
  e.xclient.data.l[4] = l4;
  Status ok = XSendEvent(dpy, target, False, NoEventMask, &e);
  XSync(dpy, False);
  if (getenv("XDND_DEBUG")) fprintf(stderr, "sent %ld to %lx: %d\n", (long)type, (unsigned long)target, ok);
}

/* Waits up to `seconds` for an event; 0 on a timeout. */
static int next_event(XEvent* e, double seconds) {
  struct timeval end, now;
  gettimeofday(&end, NULL);
  long usec = end.tv_usec + (long)(seconds * 1e6);
  end.tv_sec += usec / 1000000;
  end.tv_usec = usec % 1000000;
  for (;;) {
    if (XPending(dpy)) {
      XNextEvent(dpy, e);
      return 1;
    }
    gettimeofday(&now, NULL);
    if (now.tv_sec > end.tv_sec || (now.tv_sec == end.tv_sec && now.tv_usec >= end.tv_usec)) return 0;
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(ConnectionNumber(dpy), &fds);
    struct timeval tick = {0, 50000};
    select(ConnectionNumber(dpy) + 1, &fds, NULL, NULL, &tick);
  }
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: xdnd_drop WINDOW X Y TEXT\n");
    return 2;
  }
  dpy = XOpenDisplay(NULL);
  if (!dpy) {
    fprintf(stderr, "xdnd_drop: cannot open the display\n");
    return 2;
  }
  Window target = (Window)strtoul(argv[1], NULL, 0);
  const long x = atol(argv[2]), y = atol(argv[3]);
  const char* text = argv[4];
  a_enter = XInternAtom(dpy, "XdndEnter", False);
  a_position = XInternAtom(dpy, "XdndPosition", False);
  a_status = XInternAtom(dpy, "XdndStatus", False);
  a_drop = XInternAtom(dpy, "XdndDrop", False);
  a_finished = XInternAtom(dpy, "XdndFinished", False);
  a_selection = XInternAtom(dpy, "XdndSelection", False);
  a_action_copy = XInternAtom(dpy, "XdndActionCopy", False);
  a_uri_list = XInternAtom(dpy, "text/uri-list", False);
  a_aware = XInternAtom(dpy, "XdndAware", False);

  /* The target must say it speaks XDND. */
  Atom type;
  int format;
  unsigned long n, after;
  unsigned char* data = NULL;
  if (XGetWindowProperty(dpy, target, a_aware, 0, 1, False, AnyPropertyType, &type, &format, &n, &after, &data) !=
          Success ||
      n == 0) {
    fprintf(stderr, "xdnd_drop: window 0x%lx is not XdndAware\n", (unsigned long)target);
    return 2;
  }
  XFree(data);

  Window source = XCreateSimpleWindow(dpy, DefaultRootWindow(dpy), 0, 0, 1, 1, 0, 0, 0);
  XSetSelectionOwner(dpy, a_selection, source, CurrentTime);
  int accepted = 0;
  for (int tries = 0; tries < 8 && !accepted; ++tries) {
    /* Enter again on every try, in case the target missed it. */
    send_client(target, source, a_enter, 4L << 24, (long)a_uri_list, 0, 0);
    send_client(target, source, a_position, 0, (x << 16) | (y & 0xffff), CurrentTime, (long)a_action_copy);
    XEvent e;
    while (next_event(&e, 0.25)) {
      if (getenv("XDND_DEBUG"))
        fprintf(stderr, "event %d type %ld\n", e.type, e.type == ClientMessage ? (long)e.xclient.message_type : 0L);
      if (e.type == ClientMessage && e.xclient.message_type == a_status) {
        accepted = (e.xclient.data.l[1] & 1) != 0;
        break;
      }
    }
  }
  if (!accepted) {
    fprintf(stderr, "xdnd_drop: the target did not accept the drag\n");
    send_client(target, source, XInternAtom(dpy, "XdndLeave", False), 0, 0, 0, 0);
    return 1;
  }
  send_client(target, source, a_drop, 0, CurrentTime, 0, 0);
  XEvent e;
  while (next_event(&e, 10.0)) {
    if (e.type == SelectionRequest) {
      XSelectionRequestEvent* r = &e.xselectionrequest;
      XEvent reply;
      memset(&reply, 0, sizeof reply);
      reply.xselection.type = SelectionNotify;
      reply.xselection.display = dpy;
      reply.xselection.requestor = r->requestor;
      reply.xselection.selection = r->selection;
      reply.xselection.target = r->target;
      reply.xselection.time = r->time;
      reply.xselection.property = r->property;
      XChangeProperty(dpy, r->requestor, r->property, r->target, 8, PropModeReplace, (const unsigned char*)text,
                      (int)strlen(text));
      XSendEvent(dpy, r->requestor, False, NoEventMask, &reply);
      XFlush(dpy);
    } else if (e.type == ClientMessage && e.xclient.message_type == a_finished) {
      return 0;
    }
  }
  fprintf(stderr, "xdnd_drop: no XdndFinished from the target\n");
  return 2;
}
